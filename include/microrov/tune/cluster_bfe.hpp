// Batch fitness evaluation over the ranks of a cluster (scaleout), as a pagmo user-defined bfe.
// Every rank runs the same campaign with the same seeds, so every rank hands the same batch to
// its bfe: each evaluates its contiguous block of the batch's decision vectors (on its cores,
// through pagmo's default bfe) and the blocks are gathered on all ranks in order. Every rank then
// holds the batch's fitness bit for bit as one process would, and the algorithms go on in step
// without a master. Called only from the main thread (Parallelism::batch runs the runs in turn).
#pragma once

#include <string>

#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include "microrov/scaleout/cluster.hpp"

namespace microrov::tune {

class ClusterBfe {
 public:
  ClusterBfe() = default;  // pagmo needs it; a default one evaluates the batch on this process alone
  explicit ClusterBfe(scaleout::Cluster& cluster) : cluster_(&cluster) {}
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const;
  std::string get_name() const { return "Batch evaluation over the cluster's ranks"; }

 private:
  scaleout::Cluster* cluster_ = nullptr;
};

}  // namespace microrov::tune
