# momask_spm: the sentencepiece module (see BUILD-NOTES trap 2). Only this MODULE links
# sentencepiece (and its private protobuf); engine/model/SentencePiece.cpp opens it with dlopen.
# It lands in ${CMAKE_BINARY_DIR}/lib and installs to <prefix>/lib: the loader looks next to the
# executable and in <exe dir>/../lib, so build-tree and installed executables both find it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPM REQUIRED IMPORTED_TARGET sentencepiece)

# AtomicFile.cpp (torch-free, standalone) is compiled in to write trained models.
add_library(momask_spm MODULE SentencePieceModule.cpp ${PROJECT_SOURCE_DIR}/engine/util/AtomicFile.cpp)
target_include_directories(momask_spm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(momask_spm PRIVATE PkgConfig::SPM momask_warnings)
set_target_properties(momask_spm PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  CXX_VISIBILITY_PRESET hidden)
install(TARGETS momask_spm LIBRARY DESTINATION lib)

# Whatever links momask_model may load the module, so it gets the module's requirements:
# the module built first, and -fPIC code (CMake's default for executables is -fPIE, which with
# -z nocopyreloc turns every access to a libtorch data symbol into a text relocation).
if(TARGET momask_model)
  add_dependencies(momask_model momask_spm)
  target_compile_options(momask_model INTERFACE -fPIC)
endif()
