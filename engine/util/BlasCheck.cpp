#include "engine/util/BlasCheck.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

namespace momask {

BlasKind classifyBlasLibrary(const std::string& path) {
    for (const char* name : {"openblas", "blis", "mkl", "atlas"})
        if (path.find(name) != std::string::npos) return BlasKind::Optimised;
    const std::string file = std::filesystem::path(path).filename().string();
    return file.rfind("libblas.so", 0) == 0 ? BlasKind::Reference : BlasKind::Optimised;
}

LoadedBlas loadedBlas() {
    void* symbol = dlsym(RTLD_DEFAULT, "sgemm_");
    Dl_info info{};
    if (symbol == nullptr || dladdr(symbol, &info) == 0 || info.dli_fname == nullptr) return {};
    std::error_code error;
    std::filesystem::path file = std::filesystem::canonical(info.dli_fname, error);
    if (error) file = info.dli_fname;
    return {classifyBlasLibrary(file.string()), file.string()};
}

std::string referenceBlasWarning(const std::string& path) {
    return "momask: warning: libblas.so.3 is the slow reference BLAS (" + path +
           "); models run ~30x slower. Install OpenBLAS: apt-get install libopenblas0-openmp";
}

bool warnIfReferenceBlas() {
    static std::atomic<bool> checked{false};
    if (checked.exchange(true)) return false;
    const LoadedBlas blas = loadedBlas();
    if (blas.kind != BlasKind::Reference) return false;
    std::fprintf(stderr, "%s\n", referenceBlasWarning(blas.path).c_str());
    return true;
}

}  // namespace momask
