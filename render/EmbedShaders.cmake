# Writes a C++ file with every shaders/*.{vert,frag} as a string, so installs need no shader folder.
# Inputs: SHADER_DIR, OUTPUT.
file(GLOB shader_files "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.frag" "${SHADER_DIR}/*.geom")
list(SORT shader_files)
set(body "// Generated from shaders/ by render/EmbedShaders.cmake. Do not edit.\n#include \"render/EmbeddedShaders.h\"\n\nnamespace momask::render {\n\nconst std::map<std::string, std::string>& embeddedShaders() {\n    static const std::map<std::string, std::string> shaders = {\n")
foreach(f ${shader_files})
  get_filename_component(name "${f}" NAME)
  file(READ "${f}" text)
  string(APPEND body "        {\"${name}\", R\"momask_glsl(${text})momask_glsl\"},\n")
endforeach()
string(APPEND body "    };\n    return shaders;\n}\n\n}  // namespace momask::render\n")
file(WRITE "${OUTPUT}.tmp" "${body}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
