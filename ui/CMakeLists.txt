# momask_ui: Dear ImGui panels. Starts jobs and reads their progress; owns no long work.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(momask_ui STATIC ${UI_SOURCES})
target_link_libraries(momask_ui PUBLIC momask_render momask_model PkgConfig::IMGUI PRIVATE momask_warnings)
target_compile_definitions(momask_ui PRIVATE MOMASK_VERSION="${PROJECT_VERSION}")
# The desktop portal's file chooser (ui/PortalFileChooser) speaks D-Bus through libdbus.
pkg_check_modules(DBUS REQUIRED IMPORTED_TARGET dbus-1)
target_link_libraries(momask_ui PRIVATE PkgConfig::DBUS)
