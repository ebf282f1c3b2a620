# momask_engine: everything that is not pixels. No OpenGL, GLFW or ImGui here.
# Each room is globbed so that adding a file needs no CMake edit.
#   momask_engine  motion/ features/ data/ eval/ util/ character/ timeline/ rewrite/ lexicon/ (no libtorch: fast to build, used everywhere)
#   momask_model   model/ train/ generate/ benchmark/  (libtorch; <torch/torch.h> as a precompiled header)
file(GLOB MOMASK_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/motion/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/features/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/data/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/character/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/timeline/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rewrite/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lexicon/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp)

# tinygltf (Debian libtinygltf-dev) for glTF I/O in character/. Used header-only: the implementation
# is compiled once, in character/TinyGltf.cpp, without stb_image (images are skipped), so we need only
# the header from the TinyGLTF::TinyGLTF package, not its shared library (which pulls in libstb).
# tiny_gltf.h stays out of our headers.
find_package(TinyGLTF REQUIRED)
get_target_property(MOMASK_TINYGLTF_INCLUDE TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)

# WordNet 3.0 (Debian wordnet-dev, data in wordnet-base) for lexicon/: prompts reworded into the words
# the text encoder learnt.
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
find_library(WORDNET_LIBRARY NAMES wordnet-3.0 wordnet REQUIRED)

add_library(momask_engine STATIC ${MOMASK_ENGINE_SOURCES})
target_include_directories(momask_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(momask_engine PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE momask_warnings)
target_include_directories(momask_engine SYSTEM PRIVATE ${MOMASK_TINYGLTF_INCLUDE} ${WORDNET_INCLUDE_DIR})
target_link_libraries(momask_engine PRIVATE ${WORDNET_LIBRARY})
target_compile_definitions(momask_engine PUBLIC GLM_FORCE_CTOR_INIT GLM_ENABLE_EXPERIMENTAL)
# Where an executable in this build folder finds the shipped assets (util/AssetPaths.h).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/util/AssetPaths.cpp PROPERTIES COMPILE_DEFINITIONS
  "MOMASK_BUILD_DIR=\"${CMAKE_BINARY_DIR}\";MOMASK_SOURCE_ASSETS_DIR=\"${PROJECT_SOURCE_DIR}/assets\"")

file(GLOB MOMASK_MODEL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/train/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/generate/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*.cpp)
if(MOMASK_MODEL_SOURCES AND NOT MOMASK_FUZZ)
  add_library(momask_model STATIC ${MOMASK_MODEL_SOURCES})
  target_link_libraries(momask_model PUBLIC momask_engine torch ${CMAKE_DL_LIBS} PRIVATE momask_warnings)
  target_precompile_headers(momask_model PRIVATE <torch/torch.h>)
  # Compiled 8 files to a unit: most of a torch-including file's compile time is libtorch's inline
  # code, instantiated and optimised once per unit instead of once per file (the cold build's
  # largest share). The files' anonymous namespaces share a unit, so their helper names must differ.
  set_target_properties(momask_model PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # The sentencepiece module (see BUILD-NOTES): executables that dlopen it need -z nocopyreloc.
  target_link_options(momask_model INTERFACE -Wl,-z,nocopyreloc)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/model/spm/CMakeLists.txt AND NOT MOMASK_FUZZ)
  add_subdirectory(model/spm)
endif()
