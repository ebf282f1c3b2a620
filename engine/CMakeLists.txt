# momask_engine: everything that is not pixels. No OpenGL, GLFW or ImGui here.
# Each room is globbed so that adding a file needs no CMake edit.
file(GLOB MOMASK_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/motion/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/features/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/data/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp)

add_library(momask_engine STATIC ${MOMASK_ENGINE_SOURCES})
target_include_directories(momask_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(momask_engine PUBLIC glm::glm nlohmann_json::nlohmann_json PRIVATE momask_warnings)
target_compile_definitions(momask_engine PUBLIC GLM_FORCE_CTOR_INIT GLM_ENABLE_EXPERIMENTAL)
