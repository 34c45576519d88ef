// CSV input and output of the standalone tool (`dsph approx`).
#pragma once

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsph_particle_set.h"

namespace dsph {

// A problem with a user's input, with the file and the 1-based line it concerns
// (line 0: the file as a whole).  what() is "FILE:LINE: PROBLEM" (or "FILE: PROBLEM").
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// Reads a particle CSV with the header id,x,y,z,volume,material,f and optionally dfdx (the
// sampled derivative, which only the 1D Liu form uses; it fills ParticleSet::dfdx).  Columns
// may come in any order; other columns are refused.  Throws InputError for an unreadable file, a missing
// or repeated column, a row with the wrong number of fields, a non-numeric or non-finite
// value, a non-integer id or material, a duplicate id, or no particles.
ParticleSet read_particles_csv(const std::string& path);
// The same from a stream already open; `path` only names the input in error messages.  The
// path version opens the file and calls this one.
ParticleSet read_particles_csv(std::istream& in, const std::string& path);

// Writes id,interface,fallback,f,gx,gy,gz, one row per particle in the set's order, numbers
// with 17 significant digits.  Writes to a temporary file beside `path` and renames it, so
// a failure leaves no partial output.  Throws InputError when the file cannot be written.
void write_approximations_csv(const std::string& path, const ParticleSet& particles,
                              const std::vector<Approximation>& results);

}  // namespace dsph
