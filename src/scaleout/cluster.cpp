#include "microrov/scaleout/cluster.hpp"

#include <dlfcn.h>

#include <cstring>
#include <mutex>
#include <stdexcept>

#include "microrov/scaleout/launch.hpp"
#include "microrov/scaleout/mpi_module.hpp"
#include "microrov/scaleout/single_process.hpp"
#include "mpi_entry.hpp"

namespace microrov::scaleout {

const char* mpi_module_path() { return MICROROV_SCALEOUT_MPI_MODULE; }

Cluster& load_mpi_module(const std::string& path) {
  static std::mutex m;
  static Cluster* loaded = nullptr;
  const std::lock_guard<std::mutex> lock(m);
  if (loaded) return *loaded;
  if (path.empty())
    throw std::runtime_error("scaleout: MPI is wanted (launched by mpirun or srun, or MICROROV_MPI=1) but this build has "
                             "no MPI module: install libopenmpi-dev and rebuild (docs/scaleout.md)");
  // RTLD_GLOBAL: libmpi's own components (mca_*.so, which libmpi loads in MPI_Init) use libmpi's
  // symbols without linking it, so libmpi must be in the global scope, as for any program linked
  // with it. The module exports nothing but its entry point.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) throw std::runtime_error("scaleout: cannot load the MPI module " + path + ": " + ::dlerror());
  void* symbol = ::dlsym(handle, "microrov_scaleout_mpi_open");
  if (!symbol) {
    const char* why = ::dlerror();
    throw std::runtime_error("scaleout: the MPI module " + path + " has no microrov_scaleout_mpi_open: " +
                             (why ? why : "not found"));
  }
  MicrorovScaleoutMpiOpen open = nullptr;
  std::memcpy(&open, &symbol, sizeof open);  // POSIX: a function's address from dlsym
  loaded = open();
  return *loaded;
}

Cluster& cluster() {
  static SingleProcess one;
  static Cluster& c = launched_by_mpi() ? load_mpi_module(mpi_module_path()) : static_cast<Cluster&>(one);
  return c;
}

}  // namespace microrov::scaleout
