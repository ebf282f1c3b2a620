#include "engine/util/BlasCheck.h"

#include <gtest/gtest.h>

namespace momask {
namespace {

TEST(BlasCheck, TheDebianReferenceLibraryIsToldApartFromOptimisedOnes) {
    EXPECT_EQ(classifyBlasLibrary("/usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0"), BlasKind::Reference);
    EXPECT_EQ(classifyBlasLibrary("/usr/lib/libblas.so.3"), BlasKind::Reference);
    EXPECT_EQ(classifyBlasLibrary("/usr/lib/x86_64-linux-gnu/openblas-openmp/libblas.so.3"), BlasKind::Optimised);
    EXPECT_EQ(classifyBlasLibrary("/usr/lib/x86_64-linux-gnu/openblas-pthread/libopenblasp-r0.3.21.so"), BlasKind::Optimised);
    EXPECT_EQ(classifyBlasLibrary("/usr/lib/x86_64-linux-gnu/blis-openmp/libblas.so.3"), BlasKind::Optimised);
    EXPECT_EQ(classifyBlasLibrary("/opt/intel/lib/libmkl_rt.so.2"), BlasKind::Optimised);
}

TEST(BlasCheck, TheWarningNamesTheLibraryAndTheFix) {
    const std::string w = referenceBlasWarning("/usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0");
    EXPECT_NE(w.find("/usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0"), std::string::npos);
    EXPECT_NE(w.find("libopenblas0-openmp"), std::string::npos);
    EXPECT_EQ(w.find('\n'), std::string::npos);
}

TEST(BlasCheck, ATorchFreeProcessHasNoBlasAndStaysQuiet) {
    // engine_tests links no BLAS: nothing to warn about, and the check never prints twice.
    EXPECT_EQ(loadedBlas().kind, BlasKind::None);
    EXPECT_FALSE(warnIfReferenceBlas());
    EXPECT_FALSE(warnIfReferenceBlas());
}

}  // namespace
}  // namespace momask
