// The Abaqus Taylor bar in an axisymmetric finite-element model, for the mesh study.
//
// The benchmark's reference (Abaqus Benchmarks Guide 1.3.10) comes from one mesh, 10 x 36
// CAX4R elements.  This program solves the same problem on meshes as fine as one asks, so
// one can see where the foot radius goes as the mesh is refined.  It is not SPH and shares
// no code with the package: it is the check that does not share our method's errors.
//
// The model is the benchmark's: a rod of radius 3.2 mm and length 32.4 mm, E 110 GPa,
// nu 0.3, rho 8970 kg/m3, von Mises perfectly plastic at 314 MPa; the end on the wall has
// no axial velocity (frictionless, no separation), every other node starts at 227 m/s;
// 80 us.
//
// The element: the four-node axisymmetric quadrilateral with 2 x 2 Gauss points and a
// mean-dilatation (B-bar) volumetric part, so it neither locks in plastic flow nor has
// hourglass modes.  Updated Lagrangian, explicit central differences, the rates on the
// mid-step configuration, hypoelastic with the Jaumann rate, radial return, and
// Abaqus/Explicit's default bulk viscosity (0.06, 1.2) on the element's volumetric rate.
//
//   taylor-fe-reference [--nr 10] [--nz 36] [--cfl 0.5] [--bulk-viscosity B1 B2]
//                       [--end-time S] [--every US] [--profile FILE.csv]
//
// prints, every US microseconds if asked, the time, length, foot radius and energy change,
// and at the end one line of key=value: the final length (the highest node), the foot radius
// (the outer node of the wall face), the largest equivalent plastic strain, the energy
// change (kinetic plus internal against the initial kinetic energy) and the steps.  A mesh
// whose element turns inside out (the corner's at fine meshes) ends there with status
// "inverted" and exit status 1, its numbers those of the last whole step.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr double kRadius = 3.2e-3, kLength = 32.4e-3, kSpeed = 227.0;
constexpr double kYoung = 110e9, kPoisson = 0.3, kDensity = 8970.0, kYield = 314e6;

struct Options {
  int nr = 10, nz = 36;
  double cfl = 0.5, b1 = 0.06, b2 = 1.2, end_time = 80e-6;
  double every = 0;     // report interval (s); 0: none
  std::string profile;  // where to write the outer surface at the end ("": nowhere)
};

// Shape functions and their derivatives at the 2 x 2 Gauss points, nodes counter-clockwise.
struct Reference {
  double n[4][4], dxi[4][4], deta[4][4];  // [gauss point][node]
  Reference()
  {
    const double g = 1.0 / std::sqrt(3.0);
    const double gp[4][2] = {{-g, -g}, {g, -g}, {g, g}, {-g, g}};
    const double c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int q = 0; q < 4; ++q)
      for (int a = 0; a < 4; ++a) {
        n[q][a] = 0.25 * (1 + gp[q][0] * c[a][0]) * (1 + gp[q][1] * c[a][1]);
        dxi[q][a] = 0.25 * c[a][0] * (1 + gp[q][1] * c[a][1]);
        deta[q][a] = 0.25 * c[a][1] * (1 + gp[q][0] * c[a][0]);
      }
  }
};

// One Gauss point's geometry on a configuration: dN/dr, dN/dz, r and the weight r det J.
struct PointGeometry {
  double dndr[4], dndz[4], r, weight;
  bool valid;
};

PointGeometry point_geometry(const Reference& ref, int q, const double (&xr)[4], const double (&xz)[4])
{
  PointGeometry g{};
  double j00 = 0, j01 = 0, j10 = 0, j11 = 0;
  g.r = 0;
  for (int a = 0; a < 4; ++a) {
    j00 += ref.dxi[q][a] * xr[a];
    j01 += ref.deta[q][a] * xr[a];
    j10 += ref.dxi[q][a] * xz[a];
    j11 += ref.deta[q][a] * xz[a];
    g.r += ref.n[q][a] * xr[a];
  }
  const double det = j00 * j11 - j01 * j10;
  g.valid = det > 0 && g.r > 0;
  for (int a = 0; a < 4; ++a) {
    g.dndr[a] = (ref.dxi[q][a] * j11 - ref.deta[q][a] * j10) / det;
    g.dndz[a] = (ref.deta[q][a] * j00 - ref.dxi[q][a] * j01) / det;
  }
  g.weight = g.r * det;
  return g;
}

// The element's smallest height, its area over its longest side: the step's length.
double characteristic_length(const double (&xr)[4], const double (&xz)[4])
{
  double longest = 0;
  for (int a = 0; a < 4; ++a) {
    const int b = (a + 1) % 4;
    longest = std::max(longest, std::hypot(xr[b] - xr[a], xz[b] - xz[a]));
  }
  const double area = 0.5 * std::fabs((xr[2] - xr[0]) * (xz[3] - xz[1]) - (xr[3] - xr[1]) * (xz[2] - xz[0]));
  return area / longest;
}

struct Model {
  int nr, nz, nodes, elements;
  std::vector<std::array<int, 4>> conn;
  std::vector<double> r, z, vr, vz, fr, fz, mass;
  std::vector<char> on_wall, on_axis;
  std::vector<std::array<double, 16>> dev;   // per element: 4 points x (rr, zz, tt, rz)
  std::vector<double> mean_stress, viscous;  // per element
  std::vector<std::array<double, 4>> plastic;
};

Model make_model(int nr, int nz)
{
  Model m;
  m.nr = nr;
  m.nz = nz;
  m.nodes = (nr + 1) * (nz + 1);
  m.elements = nr * nz;
  for (int iz = 0; iz <= nz; ++iz)
    for (int ir = 0; ir <= nr; ++ir) {
      m.r.push_back(kRadius * ir / nr);
      m.z.push_back(kLength * iz / nz);
      m.on_wall.push_back(iz == 0);
      m.on_axis.push_back(ir == 0);
    }
  const auto node = [nr](int ir, int iz) { return iz * (nr + 1) + ir; };
  for (int iz = 0; iz < nz; ++iz)
    for (int ir = 0; ir < nr; ++ir)
      m.conn.push_back({node(ir, iz), node(ir + 1, iz), node(ir + 1, iz + 1), node(ir, iz + 1)});
  m.vr.assign(m.nodes, 0.0);
  m.vz.assign(m.nodes, -kSpeed);
  for (int a = 0; a < m.nodes; ++a)
    if (m.on_wall[a]) m.vz[a] = 0.0;
  m.fr.assign(m.nodes, 0.0);
  m.fz.assign(m.nodes, 0.0);
  m.mass.assign(m.nodes, 0.0);
  m.dev.assign(m.elements, {});
  m.mean_stress.assign(m.elements, 0.0);
  m.viscous.assign(m.elements, 0.0);
  m.plastic.assign(m.elements, {});
  return m;
}

void gather(const Model& m, const std::vector<double>& r, const std::vector<double>& z, int e, double (&xr)[4],
            double (&xz)[4])
{
  for (int a = 0; a < 4; ++a) {
    xr[a] = r[m.conn[e][a]];
    xz[a] = z[m.conn[e][a]];
  }
}

// Internal forces on the current configuration; false if an element has turned inside out.
bool internal_forces(const Reference& ref, Model& m, double& min_length)
{
  std::fill(m.fr.begin(), m.fr.end(), 0.0);
  std::fill(m.fz.begin(), m.fz.end(), 0.0);
  min_length = 1e300;
  for (int e = 0; e < m.elements; ++e) {
    double xr[4], xz[4];
    gather(m, m.r, m.z, e, xr, xz);
    min_length = std::min(min_length, characteristic_length(xr, xz));
    double fr[4] = {}, fz[4] = {}, bbar_r[4] = {}, bbar_z[4] = {};
    for (int q = 0; q < 4; ++q) {
      const PointGeometry g = point_geometry(ref, q, xr, xz);
      if (!g.valid) return false;
      const double* s = &m.dev[e][4 * q];
      for (int a = 0; a < 4; ++a) {
        const double hoop = ref.n[q][a] / g.r;
        fr[a] += g.weight * (g.dndr[a] * s[0] + g.dndz[a] * s[3] + hoop * s[2]);
        fz[a] += g.weight * (g.dndr[a] * s[3] + g.dndz[a] * s[1]);
        bbar_r[a] += g.weight * (g.dndr[a] + hoop);
        bbar_z[a] += g.weight * g.dndz[a];
      }
    }
    // the mean stress acts through the element's mean divergence row (B-bar): sum over the
    // points of w b_a times the one mean stress
    const double p = m.mean_stress[e] + m.viscous[e];
    for (int a = 0; a < 4; ++a) {
      m.fr[m.conn[e][a]] -= fr[a] + p * bbar_r[a];
      m.fz[m.conn[e][a]] -= fz[a] + p * bbar_z[a];
    }
  }
  return true;
}

struct Result {
  std::string status = "ok";
  long steps = 0;
  double time = 0, energy_change = 0, kinetic_left = 0, max_plastic = 0;
};

double kinetic_energy(const Model& m, double dt)
{
  // velocities at the full step: v^{n+1/2} + dt/2 a^{n+1}
  double k = 0;
  for (int a = 0; a < m.nodes; ++a) {
    double ur = m.vr[a] + 0.5 * dt * m.fr[a] / m.mass[a];
    double uz = m.vz[a] + 0.5 * dt * m.fz[a] / m.mass[a];
    if (m.on_axis[a]) ur = 0;
    if (m.on_wall[a]) uz = 0;
    k += 0.5 * m.mass[a] * (ur * ur + uz * uz);
  }
  return k;
}

Result run(const Options& opt, Model& m)
{
  const Reference ref;
  const double shear = kYoung / (2 * (1 + kPoisson));
  const double bulk = kYoung / (3 * (1 - 2 * kPoisson));
  const double wave = std::sqrt((bulk + 4 * shear / 3) / kDensity);
  Result res;

  // lumped masses: the rows of the consistent mass matrix on the initial mesh
  for (int e = 0; e < m.elements; ++e) {
    double xr[4], xz[4];
    gather(m, m.r, m.z, e, xr, xz);
    for (int q = 0; q < 4; ++q) {
      const PointGeometry g = point_geometry(ref, q, xr, xz);
      for (int a = 0; a < 4; ++a) m.mass[m.conn[e][a]] += kDensity * ref.n[q][a] * g.weight;
    }
  }
  double kinetic0 = 0;
  for (int a = 0; a < m.nodes; ++a) kinetic0 += 0.5 * m.mass[a] * (m.vr[a] * m.vr[a] + m.vz[a] * m.vz[a]);

  double min_length = 0, internal = 0, dt = 0;
  internal_forces(ref, m, min_length);
  std::vector<double> rmid(m.nodes), zmid(m.nodes);
  double t = 0, next_report = opt.every;
  while (t < opt.end_time) {
    dt = std::min(opt.cfl * min_length / wave, opt.end_time - t);
    // central differences: v^{n+1/2} = v^{n-1/2} + dt a^n (half a step at the start)
    const double kick = res.steps ? dt : 0.5 * dt;
    for (int a = 0; a < m.nodes; ++a) {
      m.vr[a] += kick * m.fr[a] / m.mass[a];
      m.vz[a] += kick * m.fz[a] / m.mass[a];
      if (m.on_axis[a]) m.vr[a] = 0;
      if (m.on_wall[a]) m.vz[a] = 0;
      rmid[a] = m.r[a] + 0.5 * dt * m.vr[a];
      zmid[a] = m.z[a] + 0.5 * dt * m.vz[a];
      m.r[a] += dt * m.vr[a];
      m.z[a] += dt * m.vz[a];
    }
    // rates on the mid-step configuration, then the stresses
    for (int e = 0; e < m.elements; ++e) {
      double xr[4], xz[4], ur[4], uz[4];
      gather(m, rmid, zmid, e, xr, xz);
      gather(m, m.vr, m.vz, e, ur, uz);
      double rate[4][5], weight[4], volume = 0, trace_bar = 0;
      for (int q = 0; q < 4; ++q) {
        const PointGeometry g = point_geometry(ref, q, xr, xz);
        if (!g.valid) {
          res.status = "inverted";
          res.time = t;
          return res;
        }
        double drr = 0, dzz = 0, dvr_dz = 0, dvz_dr = 0, vr = 0;
        for (int a = 0; a < 4; ++a) {
          drr += g.dndr[a] * ur[a];
          dzz += g.dndz[a] * uz[a];
          dvr_dz += g.dndz[a] * ur[a];
          dvz_dr += g.dndr[a] * uz[a];
          vr += ref.n[q][a] * ur[a];
        }
        const double dtt = vr / g.r;
        rate[q][0] = drr;
        rate[q][1] = dzz;
        rate[q][2] = dtt;
        rate[q][3] = 0.5 * (dvr_dz + dvz_dr);
        rate[q][4] = 0.5 * (dvr_dz - dvz_dr);  // spin W_rz
        weight[q] = g.weight;
        volume += g.weight;
        trace_bar += g.weight * (drr + dzz + dtt);
      }
      trace_bar /= volume;
      double work = 0;
      for (int q = 0; q < 4; ++q) {
        double* s = &m.dev[e][4 * q];
        const double third = (rate[q][0] + rate[q][1] + rate[q][2]) / 3.0, w = rate[q][4];
        double trial[4] = {
            s[0] + dt * (2 * shear * (rate[q][0] - third) + 2 * w * s[3]),
            s[1] + dt * (2 * shear * (rate[q][1] - third) - 2 * w * s[3]),
            s[2] + dt * (2 * shear * (rate[q][2] - third)),
            s[3] + dt * (2 * shear * rate[q][3] + w * (s[1] - s[0])),
        };
        const double tr = (trial[0] + trial[1] + trial[2]) / 3.0;  // traceless to round-off
        for (int k = 0; k < 3; ++k) trial[k] -= tr;
        const double j2 = 0.5 * (trial[0] * trial[0] + trial[1] * trial[1] + trial[2] * trial[2]) + trial[3] * trial[3];
        const double equivalent = std::sqrt(3.0 * j2);
        if (equivalent > kYield) {
          const double scale = kYield / equivalent;
          for (double& c : trial) c *= scale;
          m.plastic[e][q] += (equivalent - kYield) / (3 * shear);
          res.max_plastic = std::max(res.max_plastic, m.plastic[e][q]);
        }
        // work over the step with the mid-step deviator
        work += weight[q] * (0.5 * (s[0] + trial[0]) * rate[q][0] + 0.5 * (s[1] + trial[1]) * rate[q][1] +
                             0.5 * (s[2] + trial[2]) * rate[q][2] + (s[3] + trial[3]) * rate[q][3]);
        std::memcpy(s, trial, sizeof trial);
      }
      const double p_old = m.mean_stress[e];
      m.mean_stress[e] += dt * bulk * trace_bar;
      const double length = characteristic_length(xr, xz);
      double q = opt.b1 * kDensity * wave * length * trace_bar;
      if (trace_bar < 0) q -= kDensity * std::pow(opt.b2 * length * trace_bar, 2);
      m.viscous[e] = q;
      work += (0.5 * (p_old + m.mean_stress[e]) + q) * trace_bar * volume;
      internal += dt * work;
    }
    if (!internal_forces(ref, m, min_length)) {
      res.status = "inverted";
      res.time = t;
      return res;
    }
    t += dt;
    ++res.steps;
    // the balance after each whole step, so that a run that ends at an inverted element
    // reports the last one it completed
    const double kinetic = kinetic_energy(m, dt);
    res.energy_change = (kinetic + internal) / kinetic0 - 1;
    res.kinetic_left = kinetic / kinetic0;
    if (opt.every > 0 && t >= next_report) {
      next_report += opt.every;
      double length = 0, foot = 0;
      for (int a = 0; a < m.nodes; ++a) {
        length = std::max(length, m.z[a]);
        if (m.on_wall[a]) foot = std::max(foot, m.r[a]);
      }
      std::printf("time_us=%.3f steps=%ld dt=%.3e length_mm=%.4f foot_mm=%.4f energy_change=%+.2e\n", t * 1e6,
                  res.steps, dt, length * 1e3, foot * 1e3, res.energy_change);
      std::fflush(stdout);
    }
  }
  res.time = t;
  return res;
}

constexpr const char* kOptions =
    "[--nr N] [--nz N] [--cfl C] [--bulk-viscosity B1 B2] [--end-time S] [--every US] [--profile FILE.csv]";

[[noreturn]] void usage(const char* why)
{
  std::fprintf(stderr, "taylor-fe-reference: %s\nusage: taylor-fe-reference %s\n", why, kOptions);
  std::exit(2);
}

// The value after option argv[i], at least low (and at most high, and whole if asked).
double value(int argc, char** argv, int& i, double low, double high, bool whole)
{
  const std::string option = argv[i];
  if (i + 1 >= argc) usage((option + " lacks its value").c_str());
  char* end = nullptr;
  const double v = std::strtod(argv[++i], &end);
  if (end == argv[i] || *end != '\0' || !std::isfinite(v) || v < low || v > high || (whole && v != std::floor(v))) {
    char why[200];
    std::snprintf(why, sizeof why, "%s takes %s from %g to %g, not '%s'", option.c_str(),
                  whole ? "a whole number" : "a number", low, high, argv[i]);
    usage(why);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv)
{
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::printf("usage: taylor-fe-reference %s\n", kOptions);
      return 0;
    }
    if (a == "--nr")
      opt.nr = static_cast<int>(value(argc, argv, i, 1, 1000, true));
    else if (a == "--nz")
      opt.nz = static_cast<int>(value(argc, argv, i, 1, 4000, true));
    else if (a == "--cfl")
      opt.cfl = value(argc, argv, i, 1e-3, 1, false);
    else if (a == "--end-time")
      opt.end_time = value(argc, argv, i, 0, 1e-3, false);
    else if (a == "--every")
      opt.every = 1e-6 * value(argc, argv, i, 0, 1e3, false);
    else if (a == "--profile") {
      if (i + 1 >= argc) usage("--profile lacks its file");
      opt.profile = argv[++i];
    } else if (a == "--bulk-viscosity") {
      opt.b1 = value(argc, argv, i, 0, 10, false);
      opt.b2 = value(argc, argv, i, 0, 10, false);
    } else
      usage(("unknown option " + a).c_str());
  }
  Model m = make_model(opt.nr, opt.nz);
  const Result res = run(opt, m);
  double length = 0, axis_length = 0, foot = 0, widest = 0, lowest = 0;
  for (int a = 0; a < m.nodes; ++a) {
    lowest = std::min(lowest, m.z[a]);
    length = std::max(length, m.z[a]);
    widest = std::max(widest, m.r[a]);
    if (m.on_axis[a]) axis_length = std::max(axis_length, m.z[a]);
    if (m.on_wall[a]) foot = std::max(foot, m.r[a]);
  }
  if (!opt.profile.empty()) {
    // the outer surface, node by node from the wall up, then the wall face from the axis out
    std::FILE* out = std::fopen(opt.profile.c_str(), "w");
    if (!out) usage(("cannot write " + opt.profile).c_str());
    std::fprintf(out, "surface,r_mm,z_mm\n");
    for (int iz = 0; iz <= m.nz; ++iz) {
      const int a = iz * (m.nr + 1) + m.nr;
      std::fprintf(out, "side,%.6f,%.6f\n", m.r[a] * 1e3, m.z[a] * 1e3);
    }
    for (int ir = 0; ir <= m.nr; ++ir) std::fprintf(out, "wall,%.6f,%.6f\n", m.r[ir] * 1e3, m.z[ir] * 1e3);
    std::fclose(out);
  }
  std::printf(
      "status=%s nr=%d nz=%d elements=%d steps=%ld time_us=%.4f length_mm=%.4f "
      "axis_length_mm=%.4f foot_mm=%.4f widest_mm=%.4f max_plastic=%.4f "
      "energy_change=%.3e kinetic_left=%.4f lowest_mm=%.4f\n",
      res.status.c_str(), m.nr, m.nz, m.elements, res.steps, res.time * 1e6, length * 1e3, axis_length * 1e3,
      foot * 1e3, widest * 1e3, res.max_plastic, res.energy_change, res.kinetic_left, lowest * 1e3);
  if (res.status != "ok")
    std::fprintf(stderr,
                 "taylor-fe-reference: an element turned inside out at %.3f us: this "
                 "Lagrangian mesh cannot follow the corner's flow past that time\n",
                 res.time * 1e6);
  return res.status == "ok" ? 0 : 1;
}
