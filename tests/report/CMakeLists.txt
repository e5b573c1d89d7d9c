# The report browser test: generated reports opened in headless Chromium
# (Playwright, tests/report/browser/). Skips (exit 77) when chromium is absent.
add_test(NAME report.browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:vrpc>
                 ${CMAKE_BINARY_DIR}/report-browser
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.browser PROPERTIES LABELS report SKIP_RETURN_CODE 77 TIMEOUT 300)
