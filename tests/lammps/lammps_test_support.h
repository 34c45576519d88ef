// Shared by the LAMMPS integration tests: bimaterial particle sets written both as a
// LAMMPS data file (atom_style sph) and as the standalone tool's CSV, the sampled field
// as a LAMMPS atom-style formula and as C++, and readers for LAMMPS's dumps.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsph_particle_set.h"
#include "test_files.h"

namespace dsph_test {

// Two materials (atom types 1 and 2) with different masses and densities on a jittered
// lattice, split by a circle (2D) or a sphere (3D) of radius `radius` at the centre.
struct Bimaterial {
  int dim = 2;
  double spacing = 1.0;
  double box_lo = 0.0, box_hi = 0.0;  // cubic bounding box with a margin
  double mass[3] = {0.0, 1.0, 4.0};   // per type, 1-based
  dsph::ParticleSet particles;
  std::vector<double> rho;
};

// f = type 1: 1 + 2x - y + 0.5xy + 0.3z ; type 2: 3 - x + 4y + 0.2x^2 - z ; the LAMMPS
// formula and the C++ must stay the same expression.
inline const char* field_formula()
{
  return "(type==1)*(1.0+2.0*x-y+0.5*x*y+0.3*z)+(type==2)*(3.0-x+4.0*y+0.2*x*x-z)";
}
inline double field(int type, double x, double y, double z)
{
  return (type == 1 ? 1.0 : 0.0) * (1.0 + 2.0 * x - y + 0.5 * x * y + 0.3 * z) +
         (type == 2 ? 1.0 : 0.0) * (3.0 - x + 4.0 * y + 0.2 * x * x - z);
}

inline Bimaterial make_bimaterial(int dim, int n_per_side, double jitter, unsigned seed)
{
  Bimaterial set;
  set.dim = dim;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shift(-jitter, jitter);
  const double centre = 0.5 * (n_per_side - 1);
  const double radius = 0.3 * n_per_side;
  set.box_lo = -2.0;
  set.box_hi = n_per_side + 1.0;
  std::int64_t id = 0;
  const int nz = dim == 3 ? n_per_side : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n_per_side; ++j)
      for (int i = 0; i < n_per_side; ++i) {
        double p[3] = {i + shift(rng), j + shift(rng), dim == 3 ? k + shift(rng) : 0.0};
        double r2 = 0.0;
        for (int a = 0; a < dim; ++a) r2 += (p[a] - centre) * (p[a] - centre);
        const int type = r2 < radius * radius ? 2 : 1;
        const double rho_nominal = type == 2 ? 4.0 : 1.0;
        const double rho = rho_nominal * (1.0 + 0.05 * std::sin(0.7 * p[0] + 0.3 * p[1]));
        set.rho.push_back(rho);
        set.particles.add(++id, p[0], p[1], p[2], set.mass[type] / rho, type, field(type, p[0], p[1], p[2]));
      }
  return set;
}

inline std::string fmt17(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline void write_data_file(const Bimaterial& set, const std::string& path)
{
  std::ofstream out(path);
  const auto& p = set.particles;
  out << "DSPH integration test particles\n\n" << p.size() << " atoms\n2 atom types\n\n";
  out << fmt17(set.box_lo) << " " << fmt17(set.box_hi) << " xlo xhi\n";
  out << fmt17(set.box_lo) << " " << fmt17(set.box_hi) << " ylo yhi\n";
  if (set.dim == 3)
    out << fmt17(set.box_lo) << " " << fmt17(set.box_hi) << " zlo zhi\n";
  else
    out << "-0.5 0.5 zlo zhi\n";
  out << "\nMasses\n\n1 " << fmt17(set.mass[1]) << "\n2 " << fmt17(set.mass[2]) << "\n";
  out << "\nAtoms # sph\n\n";
  for (int i = 0; i < p.size(); ++i)
    out << p.id[i] << " " << p.material[i] << " " << fmt17(set.rho[i]) << " 0 1 " << fmt17(p.x[3 * i]) << " "
        << fmt17(p.x[3 * i + 1]) << " " << fmt17(p.x[3 * i + 2]) << "\n";
}

inline void write_particles_csv(const Bimaterial& set, const std::string& path)
{
  std::ofstream out(path);
  const auto& p = set.particles;
  out << "id,x,y,z,volume,material,f\n";
  for (int i = 0; i < p.size(); ++i)
    out << p.id[i] << "," << fmt17(p.x[3 * i]) << "," << fmt17(p.x[3 * i + 1]) << "," << fmt17(p.x[3 * i + 2]) << ","
        << fmt17(p.volume[i]) << "," << p.material[i] << "," << fmt17(p.f[i]) << "\n";
}

// The commands that set the particles up in LAMMPS (after `plugin load`).
inline std::string setup_commands(const Bimaterial& set, const std::string& data_file, double support)
{
  std::ostringstream s;
  s << "units lj\natom_style sph\natom_modify map array\n";
  s << "dimension " << set.dim << "\n";
  s << (set.dim == 3 ? "boundary f f f\n" : "boundary f f p\n");
  s << "read_data " << data_file << "\n";
  s << "pair_style zero " << fmt17(support) << "\npair_coeff * *\n";
  s << "neighbor 0.3 bin\n";
  s << "variable f atom " << field_formula() << "\n";
  return s.str();
}

// One row per atom, sorted by id: the columns after the id of a `write_dump ... custom id ...`.
inline std::vector<std::vector<double>> read_dump_rows(const std::string& path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open dump " + path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) break;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    double id;
    if (!(fields >> id)) continue;
    std::vector<double> row;
    double v;
    while (fields >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

// The tool's OUT.csv: id,interface,fallback,f,gx,gy,gz -> [interface, f, gx, gy, gz, fallback].
inline std::vector<std::vector<double>> read_tool_output(const std::string& path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream fields(line);
    std::string cell;
    while (std::getline(fields, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() != 7) continue;
    rows.push_back({v[1], v[3], v[4], v[5], v[6], v[2]});
  }
  return rows;
}

// Relative difference with a floor of 1 on the scale, for comparing fields of order one.
inline double relative_difference(double a, double b)
{
  return std::fabs(a - b) / std::max(1.0, std::max(std::fabs(a), std::fabs(b)));
}

// DSPH_TEST_WORK_DIR/name/<suite>.<test>: every test its own folder, so that tests run
// under ctest -j do not write each other's files.  Kept across calls within a test.
inline std::string work_dir(const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::path(DSPH_TEST_WORK_DIR) / name / current_test_folder();
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace dsph_test
