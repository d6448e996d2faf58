#include "gaitcycle/version.hpp"

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>

#if __has_include(<IpoptConfig.h>)
#include <IpoptConfig.h>
#endif

// One function of each library, declared weak: a build whose Ipopt has another linear
// solver, or a BLAS without Fortran names, still links, and the library is then "not
// found". A weak reference pulls nothing out of a static archive: these are functions the
// solvers' own code needs, so a static link holds them anyway.
#if __has_include(<dmumps_c.h>)
#include <dmumps_c.h>
#pragma weak dmumps_c
#else
extern "C" void dmumps_c() __attribute__((weak));
#endif
extern "C" {
void IpoptApplicationFactory() __attribute__((weak));  // in Ipopt's IpIpoptApplication.cpp
void dgemm_() __attribute__((weak));
const char* openblas_get_config() __attribute__((weak));
}

namespace gaitcycle {
namespace {

// The file holding `address`, symbolic links resolved; `base` receives its load address.
std::string file_of(const void* address, const void** base) {
  Dl_info info{};
  if (address == nullptr || dladdr(address, &info) == 0) return "";
  *base = info.dli_fbase;
  // The main program has no name of its own in the loader's list.
  const char* name = info.dli_fname && *info.dli_fname ? info.dli_fname : "/proc/self/exe";
  char resolved[PATH_MAX];
  return realpath(name, resolved) ? resolved : name;
}

LinkedLibrary locate(const char* name, std::string version, const void* function) {
  const void* own_base = nullptr;
  const void* base = nullptr;
  file_of(reinterpret_cast<const void*>(&version_report), &own_base);
  LinkedLibrary library{name, std::move(version), file_of(function, &base)};
  library.built_in = !library.file.empty() && base == own_base;
  return library;
}

}  // namespace

// version() and build_commit() are made by CMake (src/version_strings.cpp.in).

std::vector<LinkedLibrary> linked_libraries() {
#ifdef IPOPT_VERSION
  const std::string ipopt_version = IPOPT_VERSION;
#else
  const std::string ipopt_version;
#endif
#ifdef MUMPS_VERSION
  const std::string mumps_version = MUMPS_VERSION;
#else
  const std::string mumps_version;
#endif
  // OpenBLAS says which build it is (its version, threading and kernel).
  const std::string blas_version = openblas_get_config ? openblas_get_config() : "";
  const auto address = [](auto* function) { return reinterpret_cast<const void*>(function); };
  return {locate("Ipopt", ipopt_version, address(&IpoptApplicationFactory)),
          locate("MUMPS", mumps_version, address(&dmumps_c)),
          locate("BLAS", blas_version, address(&dgemm_))};
}

std::string version_report() {
  std::string report = "gaitcycle " + version() + " (commit " + build_commit() + ")\n";
  for (const LinkedLibrary& library : linked_libraries()) {
    report += library.name + (library.version.empty() ? "" : " " + library.version) + ": ";
    if (library.file.empty())
      report += "not found";
    else
      report += (library.built_in ? "linked statically into " : "") + library.file;
    report += "\n";
  }
  return report;
}

}  // namespace gaitcycle
