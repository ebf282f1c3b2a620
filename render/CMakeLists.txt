# momask_render: OpenGL 3.3 core drawing. Knows poses, not models.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.geom)
set(EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
add_custom_command(OUTPUT ${EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedShaders.cmake
  DEPENDS ${SHADER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedShaders.cmake
  COMMENT "Embedding shaders")

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momask_render STATIC ${RENDER_SOURCES} ${EMBEDDED_SHADERS})
target_link_libraries(momask_render PUBLIC momask_engine OpenGL::GL PRIVATE PkgConfig::STB momask_warnings)
