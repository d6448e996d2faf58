#pragma once
/// @file
/// Which gaitcycle this is, and which Ipopt, MUMPS and BLAS its solvers run on in this
/// process (what `gaitcycle --version` and Python's `gaitcycle.version_report()` print).

#include <string>
#include <vector>

namespace gaitcycle {

/// gaitcycle's version, "MAJOR.MINOR.PATCH".
std::string version();

/// The git commit the build was configured from (`git describe --always --dirty`), or
/// "unknown" when the source was not a git checkout.
std::string build_commit();

/// A numerical library the solvers call, as this process has it.
struct LinkedLibrary {
  std::string name;     ///< "Ipopt", "MUMPS" or "BLAS"
  std::string version;  ///< from the headers gaitcycle was compiled against; empty if none says
  /// The file its code was found in, symbolic links resolved (Debian's alternatives name
  /// the BLAS this way); empty if the library was not found.
  std::string file;
  /// Linked statically into `file`, the program or module that holds gaitcycle itself.
  bool built_in = false;
};

/// Ipopt, MUMPS and BLAS, each located at run time from the address of one of its
/// functions (dladdr), so that a static link, a shared one and Debian's BLAS alternatives
/// are all told as they are.
std::vector<LinkedLibrary> linked_libraries();

/// "gaitcycle VERSION (commit COMMIT)" and one line per linked library, e.g.
/// "BLAS: /usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0"; each line ends in '\n'.
std::string version_report();

}  // namespace gaitcycle
