# The viscomp program: one file per subcommand, each registering itself (command.hpp).
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(viscomp ${srcs})
target_compile_options(viscomp PRIVATE ${VC_WARNINGS} $<$<BOOL:${VC_WERROR}>:-Werror>)
target_compile_definitions(viscomp PRIVATE VC_VERSION="${PROJECT_VERSION}")
target_link_libraries(viscomp PRIVATE vc::vc CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# CLI11 is header-only and costs ~6 s per file to parse (15 s under ASan): parsed once.
target_precompile_headers(viscomp PRIVATE command.hpp <fmt/format.h>)
install(TARGETS viscomp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Under the sanitizers the subcommands' glue (CLI11, fmt and the option plumbing, inlined into
# every file) is compiled without optimisation: half the compile time, and it runs once per
# process. demo_pipeline.cpp instantiates the pipeline's templates, which must stay optimised.
if(VC_SANITIZE)
  target_compile_options(viscomp PRIVATE -O0)
  set_source_files_properties(demo_pipeline.cpp PROPERTIES COMPILE_OPTIONS -O1 SKIP_PRECOMPILE_HEADERS ON)
endif()
# Built in batches of files: CLI11 and fmt are header-only, and every subcommand's file used to
# compile their inline code again (8 files: 66 s of CPU alone, 19 s as one batch). Each file
# keeps its own names in namespace vc::cli::<file name>.
set_target_properties(viscomp PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
