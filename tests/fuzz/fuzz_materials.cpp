// libFuzzer target of the material-file reader: any bytes through parse_material_text, the
// entry point pair_coeff uses (read_material_file reads the file and calls it too).  A
// MaterialFileError is the reader refusing bad input, as documented; anything else (a crash,
// a hang, a leak, a sanitizer report, another exception) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dsph_materials.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<dsph::Material> materials = dsph::parse_material_text(text, "fuzz.dsph");
    // What a pair style does next with an accepted file, so that the sanitizers see the
    // result used: look a material up and take the numbers a time step is computed from.
    const dsph::Material& first = dsph::find_material(materials, materials.front().name, "fuzz.dsph");
    volatile double c = first.reference_sound_speed();
    volatile double b = first.tait_B();
    (void)c;
    (void)b;
  } catch (const dsph::MaterialFileError&) {
  }
  return 0;
}
