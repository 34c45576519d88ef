// The particle CSV reader and the result CSV writer of the standalone tool, through the
// library functions: what they accept, what they refuse, and where they say it went wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dsph_particles_csv.h"
#include "test_files.h"

namespace dsph {
namespace {

namespace fs = std::filesystem;

using dsph_test::directory_entries;
using dsph_test::read_text;
using dsph_test::split;
using dsph_test::write_text;

fs::path fresh_work_dir()
{
  return dsph_test::fresh_work_dir("csv");
}

const char* const kHeader = "id,x,y,z,volume,material,f\n";

TEST(ParticlesCsv, ReadsColumnsInAnyOrderAndKeepsRowOrder)
{
  const fs::path path = fresh_work_dir() / "in.csv";
  write_text(path,
             "f,material,id,z,y,x,volume\n"
             "1.5,2,30,0.25,-0.5,0.125,0.01\n"
             "-7e-3,1,10,0,1e2,-3,2.5e-4\n"
             "0,-4,-20,1,2,3,4\n");
  const ParticleSet particles = read_particles_csv(path.string());
  ASSERT_EQ(particles.size(), 3);
  EXPECT_EQ(particles.id, (std::vector<std::int64_t>{30, 10, -20}));
  EXPECT_EQ(particles.material, (std::vector<int>{2, 1, -4}));
  EXPECT_EQ(particles.x, (std::vector<double>{0.125, -0.5, 0.25, -3, 1e2, 0, 3, 2, 1}));
  EXPECT_EQ(particles.volume, (std::vector<double>{0.01, 2.5e-4, 4}));
  EXPECT_EQ(particles.f, (std::vector<double>{1.5, -7e-3, 0}));
}

// The stream overload is the reader itself (the path version opens and calls it): the fuzz
// target drives it from memory, so it must read what the file would give.
TEST(ParticlesCsv, ReadsFromAStreamAsFromTheFile)
{
  const std::string text = std::string(kHeader) + "7,0.5,1,2,0.1,3,-1.25\n8,1,1,1,0.2,3,4\n";
  const fs::path path = fresh_work_dir() / "in.csv";
  write_text(path, text);
  std::istringstream in(text);
  const ParticleSet from_stream = read_particles_csv(in, "memory.csv");
  const ParticleSet from_file = read_particles_csv(path.string());
  EXPECT_EQ(from_stream.id, from_file.id);
  EXPECT_EQ(from_stream.x, from_file.x);
  EXPECT_EQ(from_stream.volume, from_file.volume);
  EXPECT_EQ(from_stream.material, from_file.material);
  EXPECT_EQ(from_stream.f, from_file.f);
  std::istringstream bad(std::string(kHeader) + "7,0.5,1,2,0.1,3,x\n");
  try {
    read_particles_csv(bad, "memory.csv");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "memory.csv:2: non-numeric value 'x' in column 'f'");
  }
}

TEST(ParticlesCsv, AcceptsCrlfWhitespaceBomAndTrailingBlankLines)
{
  const fs::path path = fresh_work_dir() / "in.csv";
  write_text(path,
             "\xEF\xBB\xBF id , x,y ,z,volume,material, f\r\n"
             " 1 ,\t0.5 ,1,2,0.1, 3 ,  -1.25\r\n"
             "2,1,1,1,0.2,3,4\r\n"
             "\r\n"
             "   \n"
             "\n");
  const ParticleSet particles = read_particles_csv(path.string());
  ASSERT_EQ(particles.size(), 2);
  EXPECT_EQ(particles.id, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(particles.x, (std::vector<double>{0.5, 1, 2, 1, 1, 1}));
  EXPECT_EQ(particles.volume, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(particles.material, (std::vector<int>{3, 3}));
  EXPECT_EQ(particles.f, (std::vector<double>{-1.25, 4}));
}

TEST(ParticlesCsv, SeventeenDigitsRoundTripBitForBit)
{
  const fs::path path = fresh_work_dir() / "in.csv";
  const std::vector<double> values = {
      0.1, 1.0 / 3.0, -2.5e-300, 1.7976931348623157e308, 4.9406564584124654e-324, -0.0, 123456789.123456789};
  std::string text = kHeader;
  for (std::size_t k = 0; k < values.size(); ++k) {
    char row[256];
    const double v = values[k];
    std::snprintf(row, sizeof row, "%zu,%.17g,%.17g,%.17g,%.17g,%zu,%.17g\n", k, v, -v, v * 0.5, std::abs(v) + 1.0, k,
                  v);
    text += row;
  }
  write_text(path, text);
  const ParticleSet particles = read_particles_csv(path.string());
  ASSERT_EQ(particles.size(), static_cast<int>(values.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double v = values[k];
    EXPECT_EQ(particles.x[3 * k], v) << k;
    EXPECT_EQ(particles.x[3 * k + 1], -v) << k;
    EXPECT_EQ(particles.x[3 * k + 2], v * 0.5) << k;
    EXPECT_EQ(particles.volume[k], std::abs(v) + 1.0) << k;
    EXPECT_EQ(particles.f[k], v) << k;
    EXPECT_EQ(std::signbit(particles.f[k]), std::signbit(v)) << k;
  }
}

TEST(ParticlesCsv, WritesResultsInSetOrderWithSeventeenDigits)
{
  const fs::path dir = fresh_work_dir();
  ParticleSet particles;
  particles.add(42, 0, 0, 0, 1, 1, 0);
  particles.add(-7, 1, 0, 0, 1, 2, 0);
  particles.add(9000000000LL, 2, 0, 0, 1, 1, 0);
  std::vector<Approximation> results(3);
  results[0].f = 0.1;
  results[0].grad = {1.0 / 3.0, -2.0 / 7.0, 0.0};
  results[0].interface = true;
  results[1].f = -1e-300;
  results[1].grad = {1e300, -0.0, 5e-324};
  results[1].fallback = true;
  results[2].f = 2.0 / 3.0;
  results[2].grad = {-1.0, 12345.678901234567, 1e-20};
  results[2].interface = true;
  results[2].fallback = true;

  const fs::path path = dir / "out.csv";
  write_approximations_csv(path.string(), particles, results);
  EXPECT_EQ(directory_entries(dir), std::vector<std::string>{"out.csv"}) << "a temporary file was left behind";

  const std::vector<std::string> lines = split(read_text(path), '\n');
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "id,interface,fallback,f,gx,gy,gz");
  EXPECT_EQ(lines[1].substr(0, 8), "42,1,0,0");
  EXPECT_EQ(lines[2].substr(0, 6), "-7,0,1");
  EXPECT_EQ(lines[3].substr(0, 17), "9000000000,1,1,0.");
  for (int row = 0; row < 3; ++row) {
    const std::vector<std::string> fields = split(lines[row + 1], ',');
    ASSERT_EQ(fields.size(), 7u) << lines[row + 1];
    EXPECT_EQ(std::stoll(fields[0]), particles.id[row]);
    const Approximation& expected = results[row];
    EXPECT_EQ(fields[1], expected.interface ? "1" : "0");
    EXPECT_EQ(fields[2], expected.fallback ? "1" : "0");
    EXPECT_EQ(std::strtod(fields[3].c_str(), nullptr), expected.f) << fields[3];
    for (int a = 0; a < 3; ++a) {
      const double read_back = std::strtod(fields[4 + a].c_str(), nullptr);
      EXPECT_EQ(read_back, expected.grad[a]) << fields[4 + a];
      EXPECT_EQ(std::signbit(read_back), std::signbit(expected.grad[a])) << fields[4 + a];
    }
  }
  EXPECT_EQ(split(lines[2], ',')[5], "-0");
  EXPECT_EQ(split(lines[1], ',')[3], "0.10000000000000001");
}

TEST(ParticlesCsv, WriteReplacesAnExistingFile)
{
  const fs::path path = fresh_work_dir() / "out.csv";
  write_text(path,
             "old contents that are longer than the new ones, to catch a missing truncation\n"
             "old contents that are longer than the new ones, to catch a missing truncation\n");
  ParticleSet particles;
  particles.add(1, 0, 0, 0, 1, 1, 0);
  std::vector<Approximation> results(1);
  results[0].f = 2.5;
  write_approximations_csv(path.string(), particles, results);
  EXPECT_EQ(read_text(path), "id,interface,fallback,f,gx,gy,gz\n1,0,0,2.5,0,0,0\n");
}

TEST(ParticlesCsv, WriteFailureThrowsAndLeavesNothingBehind)
{
  const fs::path dir = fresh_work_dir();
  ParticleSet particles;
  particles.add(1, 0, 0, 0, 1, 1, 0);
  const std::vector<Approximation> results(1);

  // The output's directory does not exist: the temporary cannot even be created.
  const std::string in_missing_dir = (dir / "no-such-dir" / "out.csv").string();
  try {
    write_approximations_csv(in_missing_dir, particles, results);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), in_missing_dir);
    EXPECT_EQ(error.line(), 0);
    EXPECT_EQ(std::string(error.what()), in_missing_dir + ": cannot write file");
  }

  // The output path is a directory: the temporary is written, the rename fails, and the
  // temporary must be removed.
  fs::create_directory(dir / "taken");
  const std::string onto_directory = (dir / "taken").string();
  try {
    write_approximations_csv(onto_directory, particles, results);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), onto_directory + ": cannot write file");
  }
  EXPECT_EQ(directory_entries(dir), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_empty(dir / "taken"));
}

TEST(ParticlesCsv, WriteRefusesResultsOfAnotherSize)
{
  const fs::path path = fresh_work_dir() / "out.csv";
  write_text(path, "keep\n");
  ParticleSet particles;
  particles.add(1, 0, 0, 0, 1, 1, 0);
  particles.add(2, 1, 0, 0, 1, 1, 0);
  EXPECT_THROW(write_approximations_csv(path.string(), particles, std::vector<Approximation>(1)),
               std::invalid_argument);
  EXPECT_EQ(read_text(path), "keep\n");
}

struct BadInput {
  const char* name;
  std::string text;
  int line;             // expected InputError::line(), 0 for the whole file
  std::string problem;  // expected problem statement, exactly
};

std::ostream& operator<<(std::ostream& out, const BadInput& input)
{
  return out << input.name;
}

class ParticlesCsvRefuses : public ::testing::TestWithParam<BadInput> {};

TEST_P(ParticlesCsvRefuses, NamingLineAndProblem)
{
  const BadInput& input = GetParam();
  const fs::path path = fresh_work_dir() / "in.csv";
  write_text(path, input.text);
  try {
    read_particles_csv(path.string());
    FAIL() << "accepted:\n" << input.text;
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path.string());
    EXPECT_EQ(error.line(), input.line);
    const std::string where = input.line > 0 ? path.string() + ":" + std::to_string(input.line) : path.string();
    EXPECT_EQ(std::string(error.what()), where + ": " + input.problem);
  }
}

std::string rows(const std::vector<std::string>& lines)
{
  std::string text = kHeader;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

INSTANTIATE_TEST_SUITE_P(
    Errors, ParticlesCsvRefuses,
    ::testing::Values(
        BadInput{"EmptyFile", "", 0, "empty file"}, BadInput{"OnlyBlankLines", "\n  \r\n\n", 0, "empty file"},
        BadInput{"BlankHeaderLine", "\nid,x,y,z,volume,material,f\n1,0,0,0,1,1,0\n", 1, "blank header line"},
        BadInput{"HeaderOnly", kHeader, 0, "no particles"},
        BadInput{"HeaderAndBlankLines", std::string(kHeader) + "\n\n", 0, "no particles"},
        BadInput{"MissingColumn", "id,x,y,z,material,f\n1,0,0,0,1,0\n", 1, "missing column 'volume'"},
        BadInput{"UnknownColumn", "id,x,y,z,volume,material,f,mass\n1,0,0,0,1,1,0,1\n", 1, "unknown column 'mass'"},
        BadInput{"RepeatedColumn", "id,x,x,y,z,volume,material,f\n1,0,0,0,0,1,1,0\n", 1, "repeated column 'x'"},
        BadInput{"EmptyColumnName", "id,x,y,z,volume,material,f,\n1,0,0,0,1,1,0,\n", 1,
                 "empty column name in the header"},
        BadInput{"TooFewFields", rows({"1,0,0,0,1,1,0", "2,0,0,1,1,0"}), 3, "expected 7 fields, got 6"},
        BadInput{"TooManyFields", rows({"1,0,0,0,1,1,0,9"}), 2, "expected 7 fields, got 8"},
        BadInput{"NonNumeric", rows({"1,0,0,0,1,1,0", "2,abc,0,0,1,1,0"}), 3, "non-numeric value 'abc' in column 'x'"},
        BadInput{"TrailingGarbage", rows({"1,0,0,0,1,1,0.5kg"}), 2, "non-numeric value '0.5kg' in column 'f'"},
        BadInput{"TwoNumbersInAField", rows({"1,0,1 2,0,1,1,0"}), 2, "non-numeric value '1 2' in column 'y'"},
        BadInput{"EmptyValue", rows({"1,0,,0,1,1,0"}), 2, "empty value in column 'y'"},
        BadInput{"Infinity", rows({"1,0,0,inf,1,1,0"}), 2, "non-finite value 'inf' in column 'z'"},
        BadInput{"NotANumber", rows({"1,0,0,0,1,1,NaN"}), 2, "non-finite value 'NaN' in column 'f'"},
        BadInput{"Overflow", rows({"1,0,0,0,1e400,1,0"}), 2, "non-finite value '1e400' in column 'volume'"},
        BadInput{"FractionalId", rows({"1.5,0,0,0,1,1,0"}), 2, "non-integer value '1.5' in column 'id'"},
        BadInput{"IdInExponentForm", rows({"1e3,0,0,0,1,1,0"}), 2, "non-integer value '1e3' in column 'id'"},
        BadInput{"NonNumericId", rows({"one,0,0,0,1,1,0"}), 2, "non-numeric value 'one' in column 'id'"},
        BadInput{"FractionalMaterial", rows({"1,0,0,0,1,2.0,0"}), 2, "non-integer value '2.0' in column 'material'"},
        BadInput{"MaterialOutOfRange", rows({"1,0,0,0,1,3000000000,0"}), 2,
                 "out-of-range value '3000000000' in column 'material'"},
        BadInput{"IdOutOfRange", rows({"99999999999999999999,0,0,0,1,1,0"}), 2,
                 "out-of-range value '99999999999999999999' in column 'id'"},
        BadInput{"DuplicateId", rows({"4,0,0,0,1,1,0", "5,1,0,0,1,1,0", "6,2,0,0,1,1,0", "5,3,0,0,1,1,0"}), 5,
                 "duplicate id 5 (first on line 3)"},
        BadInput{"BlankLineBetweenRows", rows({"1,0,0,0,1,1,0", "", "2,1,0,0,1,1,0"}), 3,
                 "blank line between particle rows"},
        BadInput{"CrlfKeepsLineNumbers", "id,x,y,z,volume,material,f\r\n1,0,0,0,1,1,0\r\n2,0,0,0,1,1,x\r\n", 3,
                 "non-numeric value 'x' in column 'f'"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) { return std::string(param_info.param.name); });

TEST(ParticlesCsv, RefusesAMissingFileAndADirectory)
{
  const fs::path dir = fresh_work_dir();
  const std::string missing = (dir / "missing.csv").string();
  try {
    read_particles_csv(missing);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 0);
    EXPECT_EQ(std::string(error.what()), missing + ": cannot open file");
  }
  try {
    read_particles_csv(dir.string());
    ADD_FAILURE() << "no exception";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 0);
    EXPECT_EQ(std::string(error.what()), dir.string() + ": cannot open file (it is a directory)");
  }
}

TEST(ParticlesCsv, InputErrorFormatsFileLineAndProblem)
{
  EXPECT_STREQ(InputError("a.csv", 12, "bad thing").what(), "a.csv:12: bad thing");
  EXPECT_STREQ(InputError("a.csv", 0, "bad thing").what(), "a.csv: bad thing");
  EXPECT_EQ(InputError("a.csv", 12, "bad thing").line(), 12);
  EXPECT_EQ(InputError("a.csv", 12, "bad thing").file(), "a.csv");
}

}  // namespace
}  // namespace dsph
