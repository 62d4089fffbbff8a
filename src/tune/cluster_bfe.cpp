#include "microrov/tune/cluster_bfe.hpp"

#include <pagmo/batch_evaluators/default_bfe.hpp>
#include <stdexcept>

#include "microrov/scaleout/slice.hpp"

namespace microrov::tune {

pagmo::vector_double ClusterBfe::operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
  if (!cluster_ || cluster_->size() == 1) return pagmo::default_bfe{}(p, dvs);
  const std::size_t nx = p.get_nx(), nf = p.get_nf();
  if (nx == 0 || dvs.size() % nx != 0) throw std::invalid_argument("ClusterBfe: the batch is not a whole number of decision vectors");
  const scaleout::Slice mine = scaleout::block(dvs.size() / nx, cluster_->rank(), cluster_->size());
  const pagmo::vector_double block(dvs.begin() + static_cast<std::ptrdiff_t>(mine.begin * nx),
                                   dvs.begin() + static_cast<std::ptrdiff_t>(mine.end * nx));
  const pagmo::vector_double local = block.empty() ? pagmo::vector_double{} : pagmo::default_bfe{}(p, block);
  pagmo::vector_double all = cluster_->all_gather(local);
  if (all.size() != dvs.size() / nx * nf) throw std::runtime_error("ClusterBfe: the ranks returned another number of fitness values");
  return all;
}

}  // namespace microrov::tune
