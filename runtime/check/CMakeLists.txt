# ttb_check: the EN 1991-2 dynamic check of a bridge against the HSLM-A
# trains (`ttb check`): its description files (through the sandbox), the
# assessment over the sweep engine, and the report. Its Markdown is rendered
# with cmark-gfm (Debian libcmark-gfm-dev, libcmark-gfm-extensions-dev:
# tables are an extension).
find_library(CMARK_GFM cmark-gfm REQUIRED)
find_library(CMARK_GFM_EXTENSIONS cmark-gfm-extensions REQUIRED)
find_path(CMARK_GFM_INCLUDE cmark-gfm-core-extensions.h REQUIRED)
add_library(ttb_check STATIC ttb_check_file.c ttb_check.c ttb_check_report.c)
set_target_properties(ttb_check PROPERTIES C_EXTENSIONS OFF)
target_include_directories(ttb_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMARK_GFM_INCLUDE})
target_link_libraries(ttb_check PUBLIC libttb ttb_sandbox ttb_sweep ttb_plot
  PRIVATE ${CMARK_GFM_EXTENSIONS} ${CMARK_GFM})
