#include "dsph_particles_csv.h"

#include <fcntl.h>
#include <unistd.h>

#include <sys/stat.h>
#include <algorithm>
#include <array>
#include <cerrno>
#include <cinttypes>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string_view>
#include <unordered_map>

namespace dsph {

namespace {

std::string format_input_error(const std::string& file, int line, const std::string& problem)
{
  if (line > 0) return file + ":" + std::to_string(line) + ": " + problem;
  return file + ": " + problem;
}

// The columns of a particle file, in the order ParticleSet::add takes them; the last one,
// the sampled derivative dfdx (ParticleSet::dfdx), is optional.
enum Column { kId, kX, kY, kZ, kVolume, kMaterial, kF, kDfdx, kColumnCount };
constexpr std::array<const char*, kColumnCount> kColumnNames = {"id", "x", "y", "z", "volume", "material", "f", "dfdx"};
constexpr bool is_optional(int column)
{
  return column == kDfdx;
}

std::string_view trim(std::string_view text)
{
  const char* const blanks = " \t\r\n\v\f";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> split_fields(std::string_view line)
{
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// Reads the file's lines one by one, keeping the 1-based line number, and hides the
// platform details (CRLF endings, a leading UTF-8 byte-order mark).
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in) {}

  bool next(std::string& line)
  {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    return true;
  }
  int number() const { return number_; }

 private:
  std::istream& in_;
  int number_ = 0;
};

class RowParser {
 public:
  RowParser(const std::string& path, int line) : path_(path), line_(line) {}

  double real(std::string_view field, Column column) const
  {
    const std::string text(field);
    if (text.empty()) fail("empty value in column '" + std::string(kColumnNames[column]) + "'");
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') fail(describe("non-numeric value", text, column));
    // strtod accepts "inf" and "nan" and saturates overflow to HUGE_VAL: all refused.
    if (!std::isfinite(value)) fail(describe("non-finite value", text, column));
    return value;
  }

  std::int64_t integer(std::string_view field, Column column, std::int64_t min, std::int64_t max) const
  {
    const std::string text(field);
    if (text.empty()) fail("empty value in column '" + std::string(kColumnNames[column]) + "'");
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0') {
      // Say "not an integer" for 2.5 or 1e3, which are numbers but not integers.
      char* real_end = nullptr;
      std::strtod(text.c_str(), &real_end);
      const bool numeric = real_end != text.c_str() && *real_end == '\0';
      fail(describe(numeric ? "non-integer value" : "non-numeric value", text, column));
    }
    if (errno == ERANGE || value < min || value > max) fail(describe("out-of-range value", text, column));
    return value;
  }

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(path_, line_, problem); }

 private:
  static std::string describe(const char* what, const std::string& text, Column column)
  {
    return std::string(what) + " '" + text + "' in column '" + kColumnNames[column] + "'";
  }

  const std::string& path_;
  int line_;
};

// Maps each field position of the header to its column; throws for missing, repeated or
// unknown columns.
std::vector<Column> parse_header(const std::string& path, int line, const std::string& text)
{
  const RowParser parser(path, line);
  std::vector<Column> order;
  std::array<bool, kColumnCount> seen{};
  for (std::string_view name : split_fields(text)) {
    int column = 0;
    while (column < kColumnCount && name != kColumnNames[column]) ++column;
    if (column == kColumnCount) {
      if (name.empty()) parser.fail("empty column name in the header");
      parser.fail("unknown column '" + std::string(name) + "'");
    }
    if (seen[column]) parser.fail("repeated column '" + std::string(name) + "'");
    seen[column] = true;
    order.push_back(static_cast<Column>(column));
  }
  for (int column = 0; column < kColumnCount; ++column)
    if (!seen[column] && !is_optional(column))
      parser.fail("missing column '" + std::string(kColumnNames[column]) + "'");
  return order;
}

bool is_blank(const std::string& line)
{
  return trim(line).empty();
}

// An output file being written: a temporary beside the target, renamed over it on
// commit and removed otherwise, so readers never see a partial file.
class TemporaryOutput {
 public:
  explicit TemporaryOutput(const std::string& target) : target_(target)
  {
    std::random_device entropy;
    for (int attempt = 0; attempt < 100 && !file_; ++attempt) {
      char suffix[32];
      std::snprintf(suffix, sizeof suffix, ".tmp.%ld.%08x", static_cast<long>(getpid()), entropy());
      const std::string candidate = target + suffix;
      // 0666 so that the umask, not this code, decides the final file's permissions.
      const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd < 0) {
        if (errno == EEXIST) continue;
        break;
      }
      file_ = ::fdopen(fd, "w");
      if (!file_) {
        ::close(fd);
        ::unlink(candidate.c_str());
        break;
      }
      temp_path_ = candidate;
    }
    if (!file_) fail();
  }
  TemporaryOutput(const TemporaryOutput&) = delete;
  TemporaryOutput& operator=(const TemporaryOutput&) = delete;
  ~TemporaryOutput() { discard(); }

  std::FILE* file() const { return file_; }

  void commit()
  {
    const bool written = std::ferror(file_) == 0;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!written || !closed || std::rename(temp_path_.c_str(), target_.c_str()) != 0) fail();
    temp_path_.clear();
  }

  [[noreturn]] void fail()
  {
    discard();
    throw InputError(target_, 0, "cannot write file");
  }

 private:
  void discard()
  {
    if (file_) std::fclose(file_);
    file_ = nullptr;
    if (!temp_path_.empty()) ::unlink(temp_path_.c_str());
    temp_path_.clear();
  }

  std::string target_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
};

}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& problem)
    : std::runtime_error(format_input_error(file, line, problem)), file_(file), line_(line)
{
}

ParticleSet read_particles_csv(const std::string& path)
{
  // ifstream happily "opens" a directory and then reads nothing; say what is wrong.
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0 && S_ISDIR(status.st_mode))
    throw InputError(path, 0, "cannot open file (it is a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  return read_particles_csv(in, path);
}

ParticleSet read_particles_csv(std::istream& in, const std::string& path)
{
  LineReader reader(in);
  std::string line;
  if (!reader.next(line)) {
    if (in.bad()) throw InputError(path, 0, "cannot read file");
    throw InputError(path, 0, "empty file");
  }
  if (is_blank(line)) {
    while (reader.next(line))
      if (!is_blank(line)) throw InputError(path, 1, "blank header line");
    throw InputError(path, 0, "empty file");
  }
  const std::vector<Column> order = parse_header(path, reader.number(), line);
  const bool has_dfdx = std::find(order.begin(), order.end(), kDfdx) != order.end();

  ParticleSet particles;
  std::unordered_map<std::int64_t, int> line_of_id;
  int first_blank_line = 0;  // blank lines are allowed only at the end of the file
  while (reader.next(line)) {
    if (is_blank(line)) {
      if (first_blank_line == 0) first_blank_line = reader.number();
      continue;
    }
    if (first_blank_line != 0) throw InputError(path, first_blank_line, "blank line between particle rows");

    const RowParser parser(path, reader.number());
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.size() != order.size())
      parser.fail("expected " + std::to_string(order.size()) + " fields, got " + std::to_string(fields.size()));
    std::array<double, kColumnCount> real{};
    std::int64_t id = 0;
    int material = 0;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const Column column = order[k];
      if (column == kId)
        id = parser.integer(fields[k], column, INT64_MIN, INT64_MAX);
      else if (column == kMaterial)
        material = static_cast<int>(parser.integer(fields[k], column, INT_MIN, INT_MAX));
      else
        real[column] = parser.real(fields[k], column);
    }
    const auto [previous, inserted] = line_of_id.emplace(id, reader.number());
    if (!inserted)
      parser.fail("duplicate id " + std::to_string(id) + " (first on line " + std::to_string(previous->second) + ")");
    particles.add(id, real[kX], real[kY], real[kZ], real[kVolume], material, real[kF]);
    if (has_dfdx) particles.dfdx.push_back(real[kDfdx]);
  }
  if (in.bad()) throw InputError(path, 0, "cannot read file");
  if (particles.size() == 0) throw InputError(path, 0, "no particles");
  return particles;
}

void write_approximations_csv(const std::string& path, const ParticleSet& particles,
                              const std::vector<Approximation>& results)
{
  if (results.size() != particles.id.size())
    throw std::invalid_argument("write_approximations_csv: " + std::to_string(results.size()) + " results for " +
                                std::to_string(particles.id.size()) + " particles");
  TemporaryOutput output(path);
  std::FILE* out = output.file();
  std::fputs("id,interface,fallback,f,gx,gy,gz\n", out);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Approximation& a = results[i];
    // 17 significant digits: every double reads back bit for bit.
    std::fprintf(out, "%" PRId64 ",%d,%d,%.17g,%.17g,%.17g,%.17g\n", particles.id[i], a.interface ? 1 : 0,
                 a.fallback ? 1 : 0, a.f, a.grad[0], a.grad[1], a.grad[2]);
  }
  output.commit();
}

}  // namespace dsph
