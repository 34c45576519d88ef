// dsph-approx: applies an approximation operator (ISPH, CSPM, DSPH, adaptive, or Liu's
// explicit 1D form) to a particle set read from CSV and writes f and grad f per particle.
// Run by `./dsph approx`.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include "dsph_kernel.h"
#include "dsph_liu1d.h"
#include "dsph_operators.h"
#include "dsph_particle_set.h"
#include "dsph_particles_csv.h"

namespace dsph {
namespace {

constexpr int kExitUsage = 2;     // bad arguments or bad input: the user can fix it
constexpr int kExitInternal = 1;  // anything else

const char* const kUsage =
    "usage: dsph-approx --particles IN.csv --dim D --h H --method isph|cspm|dsph|adaptive|liu1d\n"
    "                   [--xk self|nearest|second] [--jump-threshold T] --out OUT.csv\n"
    "\n"
    "Applies an approximation operator of docs/method.md to every particle of IN.csv\n"
    "and writes the approximated value and gradient of f to OUT.csv.\n"
    "\n"
    "  --particles IN.csv  particles: a header naming the columns id,x,y,z,volume,material,f\n"
    "                      and, for liu1d only, dfdx (any order), then one row per particle\n"
    "  --dim D             dimension: 1, 2 or 3 (coordinates beyond it are ignored)\n"
    "  --h H               smoothing length (the kernel's support is 2H)\n"
    "  --method M          isph, cspm, dsph, adaptive or liu1d:\n"
    "                      adaptive = per interface particle, DSPH (x_k = x_j) where its jump\n"
    "                        indicator exceeds --jump-threshold, CSPM elsewhere (docs/choices.md);\n"
    "                      liu1d = the explicit 1D DSPH form of Liu, Liu & Lam (2003) that\n"
    "                        reproduces Table 1 of the paper; --dim 1 only, and it needs the\n"
    "                        sampled derivative in a dfdx column (src/dsph_liu1d.h)\n"
    "  --xk K              key point of dsph and liu1d: self (x_k = x_j, the default), nearest\n"
    "                      or second (the nearest or second-nearest particle of the other\n"
    "                      material); no effect for isph and cspm; adaptive uses self only\n"
    "  --jump-threshold T  adaptive only: a positive number, default 1 (DSPH where the ratio\n"
    "                      of CSPM's to DSPH's estimated error exceeds T)\n"
    "  --out OUT.csv       output: id,interface,fallback,f,gx,gy,gz, one row per particle in\n"
    "                      input order; written only when the whole run succeeds\n"
    "  --help              show this text\n"
    "\n"
    "The last line on stdout is `particles=N interface=K fallback=F`.  Errors go to stderr\n"
    "as one line; the exit status is then 2 and OUT.csv is left as it was.\n";

// A user mistake; main() reports it as one line and exits with kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string particles_path;
  int dim = 0;
  double h = 0.0;
  Method method = Method::isph;
  bool liu1d = false;  // --method liu1d: the explicit 1D form instead of `method`
  KeyPoint key_point = KeyPoint::self;
  double jump_threshold = kDefaultJumpThreshold;
  std::string out_path;
};

constexpr const char* kMethods = "isph, cspm, dsph, adaptive or liu1d";

int parse_dim(const std::string& text)
{
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || value < 1 || value > 3)
    throw UsageError("--dim must be 1, 2 or 3, got '" + text + "'");
  return static_cast<int>(value);
}

double parse_smoothing_length(const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || !(value > 0.0))
    throw UsageError("--h must be a positive finite number, got '" + text + "'");
  return value;
}

double parse_jump_threshold(const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !is_valid_jump_threshold(value))
    throw UsageError("--jump-threshold must be a positive finite number, got '" + text + "'");
  return value;
}

// Parses the command line; std::nullopt when --help was asked for.
std::optional<Options> parse_arguments(int argc, char** argv)
{
  std::optional<std::string> particles, dim, h, method, key_point, jump_threshold, out;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--help") return std::nullopt;
    std::string name = arg;
    std::optional<std::string> value;
    if (const auto equals = arg.find('='); arg.rfind("--", 0) == 0 && equals != std::string::npos) {
      name = arg.substr(0, equals);
      value = arg.substr(equals + 1);
    }
    std::optional<std::string>* slot = nullptr;
    if (name == "--particles")
      slot = &particles;
    else if (name == "--dim")
      slot = &dim;
    else if (name == "--h")
      slot = &h;
    else if (name == "--method")
      slot = &method;
    else if (name == "--xk")
      slot = &key_point;
    else if (name == "--jump-threshold")
      slot = &jump_threshold;
    else if (name == "--out")
      slot = &out;
    else if (arg.rfind("-", 0) == 0)
      throw UsageError("unknown option '" + arg + "' (see --help)");
    else
      throw UsageError("unexpected argument '" + arg + "' (see --help)");
    if (slot->has_value()) throw UsageError("option " + name + " given twice");
    if (!value) {
      // A following option word is not a value: `--out --dim 2` lacks the output path.
      if (k + 1 < argc && std::string(argv[k + 1]).rfind("--", 0) != 0) value = argv[++k];
    }
    if (!value || value->empty()) throw UsageError("option " + name + " needs a value");
    *slot = *value;
  }

  const auto require = [](const std::optional<std::string>& value, const char* name) {
    if (!value) throw UsageError(std::string("missing option ") + name + " (see --help)");
    return *value;
  };
  Options options;
  options.particles_path = require(particles, "--particles");
  options.dim = parse_dim(require(dim, "--dim"));
  options.h = parse_smoothing_length(require(h, "--h"));
  const std::string method_word = require(method, "--method");
  options.liu1d = method_word == "liu1d";
  if (!options.liu1d && !parse_method(method_word, options.method))
    throw UsageError("unknown method '" + method_word + "' (expected " + kMethods + ")");
  if (options.liu1d && options.dim != 1)
    throw UsageError("--method liu1d is a 1D form and needs --dim 1, got --dim " + std::to_string(options.dim));
  if (key_point && !parse_key_point(*key_point, options.key_point))
    throw UsageError("unknown key point '" + *key_point + "' for --xk (expected self, nearest or second)");
  if (options.method == Method::adaptive && options.key_point != KeyPoint::self)
    throw UsageError("--xk " + *key_point + " does not apply to --method adaptive, which uses x_k = x_j (self)");
  if (jump_threshold) {
    if (options.method != Method::adaptive || options.liu1d)
      throw UsageError("--jump-threshold applies to --method adaptive only, got --method " + method_word);
    options.jump_threshold = parse_jump_threshold(*jump_threshold);
  }
  options.out_path = require(out, "--out");
  return options;
}

int run(int argc, char** argv)
{
  const std::optional<Options> options = parse_arguments(argc, argv);
  if (!options) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  // Everything that can be refused is checked before the output is touched.
  const ParticleSet particles = read_particles_csv(options->particles_path);
  if (options->liu1d && particles.dfdx.empty())
    throw InputError(options->particles_path, 1,
                     "--method liu1d needs the sampled derivative: add a dfdx column to the header");
  const CubicSplineKernel kernel(options->dim, options->h);
  Summary summary;
  const std::vector<Approximation> results =
      options->liu1d
          ? approximate_all_liu1d_explicit(particles, particles.dfdx, kernel, options->key_point, &summary)
          : approximate_all(particles, kernel, options->method, options->key_point, &summary, options->jump_threshold);
  write_approximations_csv(options->out_path, particles, results);

  std::printf("method=%s", options->liu1d ? "liu1d" : method_name(options->method));
  if (options->liu1d || options->method == Method::dsph) std::printf(" xk=%s", key_point_name(options->key_point));
  if (!options->liu1d && options->method == Method::adaptive)
    std::printf(" jump_threshold=%.17g", options->jump_threshold);
  std::printf(" dim=%d h=%.17g out=%s\n", options->dim, options->h, options->out_path.c_str());
  std::printf("particles=%d interface=%d fallback=%d\n", summary.particles, summary.interface, summary.fallback);
  return std::fflush(stdout) == 0 ? 0 : kExitInternal;
}

}  // namespace
}  // namespace dsph

int main(int argc, char** argv)
{
  try {
    return dsph::run(argc, argv);
  } catch (const dsph::UsageError& error) {
    std::fprintf(stderr, "dsph approx: %s\n", error.what());
    return dsph::kExitUsage;
  } catch (const dsph::InputError& error) {
    std::fprintf(stderr, "dsph approx: %s\n", error.what());
    return dsph::kExitUsage;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "dsph approx: internal error: %s\n", error.what());
    return dsph::kExitInternal;
  }
}
