// libFuzzer target: the whole rulec front end on one input (parse, build
// the records, plan the matching order, check the rules), diagnostics into
// a null stream. Any crash, sanitizer report, leak or hang is a bug; a
// rejected file is the expected outcome for almost every input.
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <streambuf>
#include <string>

#include "rulec/builder.h"
#include "rulec/checker.h"
#include "rulec/diagnostics.h"
#include "rulec/driver.h"
#include "rulec/match_plan.h"

namespace {

// Swallows everything (the diagnostics' formatting still runs).
struct NullBuf : std::streambuf {
  int overflow(int c) override { return c; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static NullBuf buf;
  static std::ostream null(&buf);
  const std::string text(reinterpret_cast<const char*>(data), size);
  rulec::Diagnostics diag("fuzz.rules", null);
  diag.set_source(text);
  rulec::Driver drv(diag);
  // A syntax error is reported, not thrown (rulec/driver.h): an escaping
  // exception aborts the run and is a finding.
  if (!drv.parse(text)) return 0;
  rulec::RuleFileRecord rec;
  rec.path = "fuzz.rules";
  rulec::build_records(drv.file, diag, rec);
  for (rulec::RuleRecord& r : rec.rules) rulec::make_plan(r);
  // A small proof budget (region_checker.h): every proof's code runs, and a
  // mutated copy of the shipped rules (whose proofs split ~100k boxes) stays
  // far inside the per-input time limit under the sanitizers.
  rulec::check_rules(rec, diag, true, rulec::kDefaultProofClass, 200);
  return 0;
}
