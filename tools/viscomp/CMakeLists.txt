# The viscomp program: one file per subcommand, each registering itself (command.hpp).
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(viscomp ${srcs})
target_compile_options(viscomp PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>)
target_compile_definitions(viscomp PRIVATE VC_VERSION="${PROJECT_VERSION}")
target_link_libraries(viscomp PRIVATE vc::vc CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# CLI11 is header-only and costs ~6 s per file to parse (15 s under ASan): parsed once.
target_precompile_headers(viscomp PRIVATE command.hpp <fmt/format.h>)
install(TARGETS viscomp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
