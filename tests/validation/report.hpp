// Rows of the validation report: measured against reference with a tolerance, printed as they
// come and, with SHIZUKU_VALIDATION_REPORT set, appended to that file as a Markdown table
// (scripts/validate.sh writes docs/validation.md). SHIZUKU_VALIDATION_DATA names a directory
// for the data behind the plots (scripts/validate.sh draws them with gnuplot).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace shizuku::validation {

struct Row {
  std::string group, case_name, quantity;
  double measured, reference, tolerance;  // tolerance: absolute, or relative when `relative`
  bool relative;
  std::string unit = "°";  ///< unit of an absolute error
  bool at_least = false;   ///< one-sided: passes when measured >= reference (tolerance unused)
  double error() const { return relative ? measured / reference - 1 : measured - reference; }
  bool pass() const { return at_least ? measured >= reference : std::fabs(error()) <= tolerance; }
  /// The error column: "+0.32°" (absolute) or "-5.53 %" (relative).
  std::string error_text() const {
    char t[32];
    std::snprintf(t, sizeof t, "%+.2f%s", (relative ? 100 : 1) * error(),
                  relative ? " %" : unit.c_str());
    return t;
  }
  /// The tolerance column: "5°", "10 %", or "at least" for a one-sided row.
  std::string tolerance_text() const {
    if (at_least) return "at least";
    char t[32];
    std::snprintf(t, sizeof t, "%g%s", (relative ? 100 : 1) * tolerance,
                  relative ? " %" : unit.c_str());
    return t;
  }
};

inline std::vector<Row>& rows() {
  static std::vector<Row> r;
  return r;
}

inline void record(const Row& r) {
  rows().push_back(r);
  std::printf("%-13s %-38s %-12s measured %9.4g  reference %9.4g  error %9s (tol %s) %s\n",
              r.group.c_str(), r.case_name.c_str(), r.quantity.c_str(), r.measured, r.reference,
              r.error_text().c_str(), r.tolerance_text().c_str(), r.pass() ? "ok" : "FAIL");
  EXPECT_TRUE(r.pass()) << r.group << " " << r.case_name << " " << r.quantity;
}

/// Path of a plot-data file in $SHIZUKU_VALIDATION_DATA, or "" when that is not set.
inline std::string data_path(const std::string& name) {
  const char* dir = std::getenv("SHIZUKU_VALIDATION_DATA");
  return dir ? std::string(dir) + "/" + name : std::string();
}

/// Writes the rows as Markdown where asked, and to <that file>.incomplete the tests whose rows
/// may be missing: those that stopped at a fatal assertion (ASSERT_*: the rows after it were
/// never recorded). scripts/validate.sh names them in the report. (A test may record no rows
/// by design: SlidingValidation.FastHysteresisHoldsWhatTiltRunsWithoutIt only expects.)
class ReportWriter : public ::testing::Environment {
 public:
  void TearDown() override {
    const char* path = std::getenv("SHIZUKU_VALIDATION_REPORT");
    if (!path) return;
    write_incomplete(std::string(path) + ".incomplete");
    if (rows().empty()) return;
    std::ofstream out(path, std::ios::app);
    for (const Row& r : rows()) {
      char line[320];
      std::snprintf(line, sizeof line, "| %s | %s | %s | %.4g | %.4g | %s | %s | %s |\n",
                    r.group.c_str(), r.case_name.c_str(), r.quantity.c_str(), r.measured,
                    r.reference, r.error_text().c_str(), r.tolerance_text().c_str(),
                    r.pass() ? "pass" : "**fail**");
      out << line;
    }
  }

 private:
  static void write_incomplete(const std::string& path) {
    const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
    std::string lines;
    for (int i = 0; i < unit->total_test_suite_count(); ++i) {
      const ::testing::TestSuite* suite = unit->GetTestSuite(i);
      for (int j = 0; j < suite->total_test_count(); ++j) {
        const ::testing::TestInfo* t = suite->GetTestInfo(j);
        if (!t->should_run()) continue;
        const std::string name = std::string(suite->name()) + "." + t->name();
        if (t->result()->HasFatalFailure()) lines += name + " (stopped at a fatal assertion)\n";
      }
    }
    if (!lines.empty()) std::ofstream(path, std::ios::app) << lines;
  }
};
inline const auto* const kReportWriter = ::testing::AddGlobalTestEnvironment(new ReportWriter);

}  // namespace shizuku::validation
