// dsph-approx driven as a user drives it: the real binary, run through the shell, its
// stdout, stderr, exit status and output file checked against the library's answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "approx_tool_run.h"
#include "dsph_kernel.h"
#include "dsph_operators.h"
#include "dsph_particle_set.h"
#include "dsph_particles_csv.h"
#include "test_files.h"

namespace dsph {
namespace {

namespace fs = std::filesystem;

constexpr int kDim = 2;
constexpr double kSpacing = 0.1;
constexpr double kSmoothingLength = 1.3 * kSpacing;
const char* const kSmoothingLengthText = "0.13";

using dsph_test::directory_entries;
using dsph_test::read_text;
using dsph_test::shell_quote;
using dsph_test::split;
using dsph_test::write_text;

fs::path fresh_work_dir()
{
  return dsph_test::fresh_work_dir("approx");
}

using dsph_test::run_approx_tool;
using dsph_test::ToolRun;

std::string last_line(const std::string& text)
{
  const std::vector<std::string> lines = split(text, '\n');
  return lines.empty() ? std::string() : lines.back();
}

// Two materials on a jittered 2D lattice, with a jump of f across the interface, ids
// neither contiguous nor sorted, z set (and ignored in 2D), and one isolated particle
// whose degenerate neighbourhood forces a fallback.
ParticleSet make_particles()
{
  ParticleSet particles;
  int k = 0;
  for (int row = 0; row < 6; ++row) {
    for (int column = 0; column < 7; ++column, ++k) {
      const double x = column * kSpacing + 0.013 * std::sin(1.7 * k);
      const double y = row * kSpacing + 0.011 * std::cos(2.3 * k);
      const double z = 0.5 * std::sin(0.9 * k);
      const int material = column < 3 ? 1 : 2;
      const double f = material == 1 ? 1.0 + 2.0 * x - y + x * y : 3.0 + x * x - 0.5 * y;
      particles.add(1000 - 7 * k, x, y, z, kSpacing * kSpacing * (1.0 + 0.05 * std::cos(k)), material, f);
    }
  }
  particles.add(5, 5.0, 5.0, 0.0, kSpacing * kSpacing, 1, 0.75);
  return particles;
}

// Writes the set with its columns shuffled, at full precision.
void write_particles(const fs::path& path, const ParticleSet& particles)
{
  std::string text = "volume,f,id,material,z,x,y\n";
  for (int i = 0; i < particles.size(); ++i) {
    char row[512];
    std::snprintf(row, sizeof row, "%.17g,%.17g,%lld,%d,%.17g,%.17g,%.17g\n", particles.volume[i], particles.f[i],
                  static_cast<long long>(particles.id[i]), particles.material[i], particles.x[3 * i + 2],
                  particles.x[3 * i], particles.x[3 * i + 1]);
    text += row;
  }
  write_text(path, text);
}

// Interface particles counted by brute force, independently of the cell list.
int count_interface_particles(const ParticleSet& particles)
{
  int count = 0;
  const double support = 2.0 * kSmoothingLength;
  for (int i = 0; i < particles.size(); ++i) {
    for (int j = 0; j < particles.size(); ++j) {
      const double dx = particles.x[3 * i] - particles.x[3 * j];
      const double dy = particles.x[3 * i + 1] - particles.x[3 * j + 1];
      if (particles.material[i] != particles.material[j] && dx * dx + dy * dy < support * support) {
        ++count;
        break;
      }
    }
  }
  return count;
}

struct Configuration {
  const char* method;
  const char* key_point;  // nullptr: --xk not given
};

std::ostream& operator<<(std::ostream& out, const Configuration& c)
{
  return out << c.method << "/" << (c.key_point ? c.key_point : "(default)");
}

std::vector<Approximation> reference(const ParticleSet& particles, const Configuration& configuration, Summary* summary)
{
  Method method;
  KeyPoint key_point = KeyPoint::self;
  EXPECT_TRUE(parse_method(configuration.method, method));
  if (configuration.key_point) {
    EXPECT_TRUE(parse_key_point(configuration.key_point, key_point));
  }
  return approximate_all(particles, CubicSplineKernel(kDim, kSmoothingLength), method, key_point, summary);
}

// Equal to 1e-15 relative; an exact zero must stay an exact zero.
void expect_close(double actual, double expected, const std::string& what)
{
  if (expected == 0.0)
    EXPECT_EQ(actual, 0.0) << what;
  else
    EXPECT_LE(std::abs(actual - expected), 1e-15 * std::abs(expected)) << what << ": " << actual << " vs " << expected;
}

std::vector<std::string> good_arguments(const fs::path& in, const fs::path& out, const Configuration& configuration)
{
  std::vector<std::string> args = {"--particles", in.string(),          "--dim",    std::to_string(kDim),
                                   "--h",         kSmoothingLengthText, "--method", configuration.method,
                                   "--out",       out.string()};
  if (configuration.key_point) {
    args.push_back("--xk");
    args.push_back(configuration.key_point);
  }
  return args;
}

class ApproxCliMatchesLibrary : public ::testing::TestWithParam<Configuration> {};

TEST_P(ApproxCliMatchesLibrary, OnAGeneratedSet)
{
  const Configuration configuration = GetParam();
  const fs::path dir = fresh_work_dir();
  const ParticleSet particles = make_particles();
  ASSERT_EQ(std::stod(kSmoothingLengthText), kSmoothingLength);
  write_particles(dir / "in.csv", particles);
  // The tool reads what was written, bit for bit.
  const ParticleSet read_back = read_particles_csv((dir / "in.csv").string());
  ASSERT_EQ(read_back.id, particles.id);
  ASSERT_EQ(read_back.x, particles.x);
  ASSERT_EQ(read_back.f, particles.f);
  ASSERT_EQ(read_back.volume, particles.volume);
  ASSERT_EQ(read_back.material, particles.material);

  Summary summary;
  const std::vector<Approximation> expected = reference(particles, configuration, &summary);
  ASSERT_EQ(summary.particles, particles.size());
  ASSERT_EQ(summary.interface, count_interface_particles(particles));
  ASSERT_GT(summary.interface, 0);
  ASSERT_LT(summary.interface, particles.size());

  const ToolRun run = run_approx_tool(good_arguments(dir / "in.csv", dir / "out.csv", configuration), dir);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(last_line(run.out), "particles=" + std::to_string(particles.size()) +
                                    " interface=" + std::to_string(summary.interface) +
                                    " fallback=" + std::to_string(summary.fallback));
  EXPECT_EQ(run.out.back(), '\n');
  EXPECT_EQ(directory_entries(dir), (std::vector<std::string>{"in.csv", "out.csv"}));

  const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(particles.size()) + 1);
  EXPECT_EQ(lines[0], "id,interface,fallback,f,gx,gy,gz");
  int interface_rows = 0, fallback_rows = 0;
  for (int i = 0; i < particles.size(); ++i) {
    const std::vector<std::string> fields = split(lines[i + 1], ',');
    ASSERT_EQ(fields.size(), 7u) << lines[i + 1];
    const std::string where = "row " + std::to_string(i + 1) + " (" + lines[i + 1] + ")";
    EXPECT_EQ(std::stoll(fields[0]), particles.id[i]) << where;
    EXPECT_EQ(fields[1], expected[i].interface ? "1" : "0") << where;
    EXPECT_EQ(fields[2], expected[i].fallback ? "1" : "0") << where;
    interface_rows += fields[1] == "1";
    fallback_rows += fields[2] == "1";
    expect_close(std::strtod(fields[3].c_str(), nullptr), expected[i].f, where + " f");
    for (int a = 0; a < 3; ++a)
      expect_close(std::strtod(fields[4 + a].c_str(), nullptr), expected[i].grad[a],
                   where + " grad " + std::to_string(a));
  }
  EXPECT_EQ(interface_rows, summary.interface);
  EXPECT_EQ(fallback_rows, summary.fallback);
  // The isolated particle: no neighbour, so a zero gradient; the corrected operators cannot
  // normalise and keep its sample, counted as a fallback (method.md).
  if (std::string(configuration.method) == "isph")
    EXPECT_EQ(lines.back().substr(0, 6), "5,0,0,");
  else
    EXPECT_EQ(lines.back(), "5,0,1,0.75,0,0,0");
  EXPECT_EQ(lines.back().substr(lines.back().size() - 6), ",0,0,0");
}

INSTANTIATE_TEST_SUITE_P(ApproxCli, ApproxCliMatchesLibrary,
                         ::testing::Values(Configuration{"isph", nullptr}, Configuration{"cspm", nullptr},
                                           Configuration{"dsph", nullptr}, Configuration{"dsph", "self"},
                                           Configuration{"dsph", "nearest"}, Configuration{"dsph", "second"}),
                         [](const ::testing::TestParamInfo<Configuration>& param_info) {
                           return std::string(param_info.param.method) + "_" +
                                  (param_info.param.key_point ? param_info.param.key_point : "default");
                         });

bool same_results(const std::vector<Approximation>& a, const std::vector<Approximation>& b)
{
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].f != b[i].f || a[i].grad != b[i].grad) return false;
  return true;
}

// The comparison above only proves the tool passes method and key point through if the
// configurations give different answers on the generated set.
TEST(ApproxCli, GeneratedSetTellsTheConfigurationsApart)
{
  const ParticleSet particles = make_particles();
  const std::vector<Configuration> distinct = {
      {"isph", nullptr}, {"cspm", nullptr}, {"dsph", "self"}, {"dsph", "nearest"}, {"dsph", "second"}};
  std::vector<std::vector<Approximation>> results;
  for (const Configuration& c : distinct) results.push_back(reference(particles, c, nullptr));
  for (std::size_t a = 0; a < results.size(); ++a)
    for (std::size_t b = a + 1; b < results.size(); ++b)
      EXPECT_FALSE(same_results(results[a], results[b])) << distinct[a] << " vs " << distinct[b];
  // In 2D, not 3D: z is in the file and must be ignored.
  const std::vector<Approximation> in_3d =
      approximate_all(particles, CubicSplineKernel(3, kSmoothingLength), Method::cspm, KeyPoint::self);
  EXPECT_FALSE(same_results(results[1], in_3d));
}

TEST(ApproxCli, KeyPointHasNoEffectOutsideDsph)
{
  const fs::path dir = fresh_work_dir();
  write_particles(dir / "in.csv", make_particles());
  for (const char* method : {"isph", "cspm"}) {
    const ToolRun plain = run_approx_tool(good_arguments(dir / "in.csv", dir / "plain.csv", {method, nullptr}), dir);
    const ToolRun keyed = run_approx_tool(good_arguments(dir / "in.csv", dir / "keyed.csv", {method, "nearest"}), dir);
    ASSERT_EQ(plain.status, 0) << plain.err;
    ASSERT_EQ(keyed.status, 0) << keyed.err;
    EXPECT_EQ(last_line(plain.out), last_line(keyed.out));
    EXPECT_EQ(read_text(dir / "plain.csv"), read_text(dir / "keyed.csv")) << method;
  }
}

TEST(ApproxCli, AcceptsOptionEqualsValueAndOverwritesAnEarlierOutput)
{
  const fs::path dir = fresh_work_dir();
  const ParticleSet particles = make_particles();
  write_particles(dir / "in.csv", particles);
  write_text(dir / "out.csv", "an older result\n");
  const ToolRun run = run_approx_tool({"--method=cspm", "--out=" + (dir / "out.csv").string(), "--h=0.13", "--dim=2",
                                       "--particles=" + (dir / "in.csv").string()},
                                      dir);
  ASSERT_EQ(run.status, 0) << run.err;
  Summary summary;
  const std::vector<Approximation> expected = reference(particles, {"cspm", nullptr}, &summary);
  const std::vector<std::string> lines = split(read_text(dir / "out.csv"), '\n');
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(particles.size()) + 1);
  const std::vector<std::string> first = split(lines[1], ',');
  ASSERT_EQ(first.size(), 7u);
  expect_close(std::strtod(first[3].c_str(), nullptr), expected[0].f, "f of the first particle");
  expect_close(std::strtod(first[4].c_str(), nullptr), expected[0].grad[0], "gx of the first particle");
}

TEST(ApproxCli, HelpPrintsUsageToStdout)
{
  const fs::path dir = fresh_work_dir();
  const ToolRun run = run_approx_tool({"--help"}, dir);
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out.rfind("usage: dsph-approx", 0), 0u) << run.out;
  for (const char* option : {"--particles", "--dim", "--h", "--method", "--xk", "--out", "isph", "cspm", "dsph", "self",
                             "nearest", "second"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
  EXPECT_EQ(directory_entries(dir), std::vector<std::string>{});
}

// A failing run: the arguments, with @IN@ (a good particle file), @BAD@ (a file holding
// `bad_input`), @OUT@ and @DIR@ replaced; the one stderr line expected, with the same
// replacements.
struct Failure {
  const char* name;
  std::vector<std::string> args;
  std::string expected_error;
  std::string bad_input = "";
};

std::ostream& operator<<(std::ostream& out, const Failure& failure)
{
  return out << failure.name;
}

std::string substitute(std::string text, const fs::path& dir)
{
  const std::pair<const char*, std::string> replacements[] = {{"@IN@", (dir / "in.csv").string()},
                                                              {"@BAD@", (dir / "bad.csv").string()},
                                                              {"@OUT@", (dir / "out.csv").string()},
                                                              {"@DIR@", dir.string()}};
  for (const auto& [placeholder, value] : replacements)
    for (std::size_t at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder, at))
      text.replace(at, std::string(placeholder).size(), value);
  return text;
}

class ApproxCliFails : public ::testing::TestWithParam<Failure> {};

TEST_P(ApproxCliFails, OneLineStatusTwoNoOutput)
{
  const Failure& failure = GetParam();
  const fs::path dir = fresh_work_dir();
  write_particles(dir / "in.csv", make_particles());
  if (!failure.bad_input.empty()) write_text(dir / "bad.csv", failure.bad_input);
  std::vector<std::string> args;
  for (const std::string& arg : failure.args) args.push_back(substitute(arg, dir));
  const std::string expected_error = substitute(failure.expected_error, dir) + "\n";
  const std::vector<std::string> inputs_only = directory_entries(dir);

  // No output yet: none may appear, not even a temporary.
  const ToolRun first = run_approx_tool(args, dir);
  EXPECT_EQ(first.status, 2);
  EXPECT_EQ(first.err, expected_error);
  EXPECT_EQ(std::count(first.err.begin(), first.err.end(), '\n'), 1) << first.err;
  EXPECT_EQ(first.out, "");
  EXPECT_EQ(directory_entries(dir), inputs_only);

  // An output from an earlier run: it must survive the failed run untouched.
  const std::string earlier = "id,interface,fallback,f,gx,gy,gz\n1,0,0,0.5,0,0,0\n";
  write_text(dir / "out.csv", earlier);
  const ToolRun second = run_approx_tool(args, dir);
  EXPECT_EQ(second.status, 2);
  EXPECT_EQ(second.err, expected_error);
  EXPECT_EQ(read_text(dir / "out.csv"), earlier);
}

const std::string kHeader = "id,x,y,z,volume,material,f\n";

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more)
{
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

const std::vector<std::string> kAllButMethod = {"--particles", "@IN@", "--dim", "2", "--h", "0.13", "--out", "@OUT@"};
const std::vector<std::string> kAllButDim = {"--particles", "@IN@", "--h",   "0.13",
                                             "--method",    "dsph", "--out", "@OUT@"};
const std::vector<std::string> kAllButH = {"--particles", "@IN@", "--dim", "2", "--method", "dsph", "--out", "@OUT@"};
const std::vector<std::string> kAllButInput = {"--dim", "2", "--h", "0.13", "--method", "dsph", "--out", "@OUT@"};
const std::vector<std::string> kAllButOut = {"--particles", "@IN@", "--dim", "2", "--h", "0.13", "--method", "dsph"};
const std::vector<std::string> kAll = with(kAllButMethod, {"--method", "dsph"});

Failure bad_dim(const char* name, const char* value)
{
  return {name, with(kAllButDim, {"--dim", value}),
          std::string("dsph approx: --dim must be 1, 2 or 3, got '") + value + "'"};
}

Failure bad_h(const char* name, const char* value)
{
  return {name, with(kAllButH, {"--h", value}),
          std::string("dsph approx: --h must be a positive finite number, got '") + value + "'"};
}

Failure bad_file(const char* name, const std::string& text, const std::string& where_and_problem)
{
  return {name, with(kAllButInput, {"--particles", "@BAD@"}), "dsph approx: @BAD@" + where_and_problem, text};
}

INSTANTIATE_TEST_SUITE_P(
    Errors, ApproxCliFails,
    ::testing::Values(
        Failure{"NoArguments", {}, "dsph approx: missing option --particles (see --help)"},
        Failure{"UnknownOption", with(kAll, {"--bogus", "1"}), "dsph approx: unknown option '--bogus' (see --help)"},
        Failure{"StrayArgument", with(kAll, {"extra"}), "dsph approx: unexpected argument 'extra' (see --help)"},
        Failure{"MissingParticles", kAllButInput, "dsph approx: missing option --particles (see --help)"},
        Failure{"MissingDim", kAllButDim, "dsph approx: missing option --dim (see --help)"},
        Failure{"MissingH", kAllButH, "dsph approx: missing option --h (see --help)"},
        Failure{"MissingMethod", kAllButMethod, "dsph approx: missing option --method (see --help)"},
        Failure{"MissingOut", kAllButOut, "dsph approx: missing option --out (see --help)"},
        Failure{"MissingValueAtEnd", with(kAllButOut, {"--out"}), "dsph approx: option --out needs a value"},
        Failure{"MissingValueBeforeOption", with(kAllButMethod, {"--method", "--xk", "self"}),
                "dsph approx: option --method needs a value"},
        Failure{"EmptyValue", with(kAllButMethod, {"--method", ""}), "dsph approx: option --method needs a value"},
        Failure{"EmptyEqualsValue", with(kAllButMethod, {"--method="}), "dsph approx: option --method needs a value"},
        Failure{"RepeatedOption", with(kAll, {"--dim", "3"}), "dsph approx: option --dim given twice"},
        bad_dim("DimZero", "0"), bad_dim("DimFour", "4"), bad_dim("DimNegative", "-1"), bad_dim("DimFractional", "2.5"),
        bad_dim("DimWord", "two"), bad_dim("DimTrailing", "2x"), bad_h("HZero", "0"), bad_h("HNegative", "-0.1"),
        bad_h("HInfinite", "inf"), bad_h("HNaN", "nan"), bad_h("HOverflow", "1e400"), bad_h("HWord", "abc"),
        bad_h("HTrailing", "0.1m"),
        Failure{"UnknownMethod", with(kAllButMethod, {"--method", "sph"}),
                "dsph approx: unknown method 'sph' (expected isph, cspm, dsph, adaptive or liu1d)"},
        Failure{"MethodIsCaseSensitive", with(kAllButMethod, {"--method", "DSPH"}),
                "dsph approx: unknown method 'DSPH' (expected isph, cspm, dsph, adaptive or liu1d)"},
        Failure{"UnknownKeyPoint", with(kAll, {"--xk", "far"}),
                "dsph approx: unknown key point 'far' for --xk (expected self, nearest or second)"},
        Failure{"MissingInputFile", with(kAllButInput, {"--particles", "@DIR@/none.csv"}),
                "dsph approx: @DIR@/none.csv: cannot open file"},
        bad_file("EmptyFile", "\n", ": empty file"), bad_file("HeaderOnly", kHeader, ": no particles"),
        bad_file("MissingColumn", "id,x,y,z,material,f\n1,0,0,0,1,0\n", ":1: missing column 'volume'"),
        bad_file("UnknownColumn", "id,x,y,z,volume,material,f,rho\n1,0,0,0,1,1,0,1\n", ":1: unknown column 'rho'"),
        bad_file("RepeatedColumn", "id,id,x,y,z,volume,material,f\n1,1,0,0,0,1,1,0\n", ":1: repeated column 'id'"),
        bad_file("WrongFieldCount", kHeader + "1,0,0,0,1,1,0\n2,0,0,0,1,1\n", ":3: expected 7 fields, got 6"),
        bad_file("NonNumeric", kHeader + "1,0,0,0,1,1,0\n2,0,0,0,1,1,0\n3,abc,0,0,1,1,0\n",
                 ":4: non-numeric value 'abc' in column 'x'"),
        bad_file("NonFinite", kHeader + "1,0,0,0,1,1,inf\n", ":2: non-finite value 'inf' in column 'f'"),
        bad_file("NonIntegerMaterial", kHeader + "1,0,0,0,1,1.5,0\n",
                 ":2: non-integer value '1.5' in column 'material'"),
        bad_file("DuplicateId", kHeader + "7,0,0,0,1,1,0\n8,0,0,0,1,1,0\n7,1,0,0,1,1,0\n",
                 ":4: duplicate id 7 (first on line 2)"),
        bad_file("CrlfInput", "id,x,y,z,volume,material,f\r\n1,0,0,0,1,1,0\r\n2,0,0\r\n",
                 ":3: expected 7 fields, got 3"),
        Failure{"OutputDirectoryMissing", with(kAllButOut, {"--out", "@DIR@/missing/out.csv"}),
                "dsph approx: @DIR@/missing/out.csv: cannot write file"}),
    [](const ::testing::TestParamInfo<Failure>& param_info) { return std::string(param_info.param.name); });

// The output path names a directory: the run fails after the temporary was written, and
// the temporary must not be left behind.
TEST(ApproxCli, OutputOntoADirectoryLeavesNoTemporary)
{
  const fs::path dir = fresh_work_dir();
  write_particles(dir / "in.csv", make_particles());
  fs::create_directory(dir / "out.csv");
  std::vector<std::string> args;
  for (const std::string& arg : with(kAllButOut, {"--out", "@OUT@"})) args.push_back(substitute(arg, dir));
  const ToolRun run = run_approx_tool(args, dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "dsph approx: " + (dir / "out.csv").string() + ": cannot write file\n");
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(directory_entries(dir), (std::vector<std::string>{"in.csv", "out.csv"}));
  EXPECT_TRUE(fs::is_empty(dir / "out.csv"));
}

}  // namespace
}  // namespace dsph
