// libFuzzer target of the particle-CSV reader: any bytes through read_particles_csv(stream),
// the reader itself (the path version that dsph-approx calls opens the file and calls it).
// An InputError is the reader refusing bad input, as documented; anything else (a crash, a
// hang, a leak, a sanitizer report, another exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "dsph_particles_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const dsph::ParticleSet particles = dsph::read_particles_csv(in, "fuzz.csv");
    // An accepted set is consistent: one entry per particle in every array.
    const std::size_t n = particles.id.size();
    if (particles.x.size() != 3 * n || particles.volume.size() != n || particles.material.size() != n ||
        particles.f.size() != n || (!particles.dfdx.empty() && particles.dfdx.size() != n))
      __builtin_trap();
  } catch (const dsph::InputError&) {
  }
  return 0;
}
