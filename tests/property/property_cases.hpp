#pragma once
// A RapidCheck property run with a case count of its own: RC_GTEST_PROP takes RapidCheck's
// default of 100 cases, too many for properties whose every case is a search of a second. The
// seed and everything else stay those of RC_PARAMS (tests/property/CMakeLists.txt); a
// max_success given there wins over the count here, so that a run by hand can ask for more.
#include <rapidcheck.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

namespace hexaglide::property {

/// Runs `property` (a callable taking generated arguments, as RC_GTEST_PROP's body) for `cases`
/// successful cases and fails the current GoogleTest test with RapidCheck's report (the seed,
/// the shrunk counterexample) when a case fails.
template <typename Property>
void check_cases(int cases, Property&& property) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata metadata;
  metadata.id = std::string(info->test_suite_name()) + "/" + info->name();
  metadata.description = info->name();
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  const char* given = std::getenv("RC_PARAMS");
  if (given == nullptr || std::string(given).find("max_success") == std::string::npos) params.maxSuccess = cases;
  const rc::detail::TestResult result = rc::detail::checkTestable(std::forward<Property>(property), metadata, params);
  std::ostringstream report;
  rc::detail::printResultMessage(result, report);
  if (result.template is<rc::detail::SuccessResult>())
    std::printf("%s\n", report.str().c_str());
  else
    ADD_FAILURE() << report.str();
}

}  // namespace hexaglide::property
