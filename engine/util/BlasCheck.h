#pragma once
// Which BLAS this process really calls (BUILD-NOTES trap 1): Debian's libtorch calls whatever
// libblas.so.3 resolves to, and a plain install leaves the netlib reference BLAS there, ~33x
// slower than OpenBLAS for the models. Model-using commands call warnIfReferenceBlas() at start-up.
//
// The library is found the way libtorch's own calls are bound: the global symbol scope's
// definition of sgemm_ (dlsym(RTLD_DEFAULT)), its file (dladdr), with symlinks resolved — so the
// Debian alternatives link libblas.so.3 -> .../blas/libblas.so.3.x reads as the reference BLAS.
#include <string>

namespace momask {

enum class BlasKind {
    None,        // no BLAS is loaded (sgemm_ is undefined in this process)
    Reference,   // the netlib reference libblas (Debian's libblas3: .../blas/libblas.so.3.x)
    Optimised,   // OpenBLAS, BLIS, MKL, ATLAS or anything else that defines sgemm_
};

struct LoadedBlas {
    BlasKind kind = BlasKind::None;
    std::string path;   // the library file defining sgemm_ (symlinks resolved), empty for None
};

// A library file defining sgemm_ -> its kind: a file named libblas.so* whose path names no
// optimised implementation (openblas, blis, mkl, atlas) is the reference one.
BlasKind classifyBlasLibrary(const std::string& path);
// The BLAS that sgemm_ calls in this process.
LoadedBlas loadedBlas();

// The one-line warning for a reference BLAS at `path`.
std::string referenceBlasWarning(const std::string& path);
// Prints referenceBlasWarning to stderr when this process calls the reference BLAS, at most once
// per process (thread-safe). Returns true when this call printed it.
bool warnIfReferenceBlas();

}  // namespace momask
