#include "dsph_particle_set.h"

#include "dsph_cell_list.h"

namespace dsph {

void ParticleSet::add(std::int64_t id_, double x_, double y_, double z_, double volume_, int material_, double f_)
{
  id.push_back(id_);
  x.push_back(x_);
  x.push_back(y_);
  x.push_back(z_);
  volume.push_back(volume_);
  material.push_back(material_);
  f.push_back(f_);
}

int find_key_point(const ParticleSet& particles, int dim, int i, KeyPoint key_point)
{
  if (key_point == KeyPoint::self) return -1;
  KeyPointSearch search;
  const double* xi = particles.x.data() + 3 * i;
  for (int j = 0; j < particles.size(); ++j) {
    if (particles.material[j] == particles.material[i]) continue;
    search.offer(j, distance_squared(xi, particles.x.data() + 3 * j, dim), particles.id[j]);
  }
  return search.pick(key_point);
}

std::vector<Approximation> approximate_all(const ParticleSet& particles, const CubicSplineKernel& kernel, Method method,
                                           KeyPoint key_point, Summary* summary, double jump_threshold)
{
  const int n = particles.size();
  const CellList cells(particles.x.data(), n, kernel.dim(), kernel.support());
  const ParticleView view = particles.view();
  std::vector<Approximation> results(n);
  std::vector<int> neighbours;
  Summary counts;
  counts.particles = n;
  for (int i = 0; i < n; ++i) {
    cells.neighbours(i, neighbours);
    int key = -1;
    if (method == Method::dsph && key_point != KeyPoint::self) {
      // Only interface particles use a key point; elsewhere DSPH is CSPM.
      if (is_interface(kernel, view, i, neighbours.data(), static_cast<int>(neighbours.size())))
        key = find_key_point(particles, kernel.dim(), i, key_point);
    }
    results[i] = approximate(kernel, method, view, i, neighbours.data(), static_cast<int>(neighbours.size()), key,
                             jump_threshold);
    counts.interface += results[i].interface ? 1 : 0;
    counts.fallback += results[i].fallback ? 1 : 0;
  }
  if (summary) *summary = counts;
  return results;
}

}  // namespace dsph
