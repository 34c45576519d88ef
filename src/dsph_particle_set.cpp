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
  // Only interface particles use a key point; elsewhere DSPH is CSPM.
  const bool use_key_point = method == Method::dsph && key_point != KeyPoint::self;
  const ParticleView view = particles.view();
  return apply_to_all(particles, kernel, use_key_point, key_point, summary,
                      [&](int i, const int* neighbours, int n_neighbours, int key) {
                        return approximate(kernel, method, view, i, neighbours, n_neighbours, key, jump_threshold);
                      });
}

}  // namespace dsph
