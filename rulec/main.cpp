// rulec: the rule compiler (README, "Rule authors").
//
//   rulec --check FILE...                 prove the rules, print "FILE: N rules ok"
//   rulec --emit-cpp DIR [--name N] FILE...  write DIR/N_rules.h and DIR/N_rules.cpp
//                                            per file (N: the file's stem)
//
// --check makes the proofs over the tolerance region (region_checker.h)
// errors; a plain --emit-cpp (the build) reports them as warnings, because
// the runtime validates every placement exactly: such a rule wastes steps,
// it makes no bad mesh. Everything else is an error in both modes.
//
// Exit status: 0 ok, 1 a rule file has errors, 2 usage error or unreadable
// file. On error nothing is written.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "rulec/builder.h"
#include "rulec/checker.h"
#include "rulec/diagnostics.h"
#include "rulec/driver.h"
#include "rulec/emit_matchers.h"
#include "rulec/emit_tables.h"
#include "rulec/match_plan.h"

namespace {

const char* kUsage =
    "usage: rulec --check [options] FILE...\n"
    "       rulec --emit-cpp OUTDIR [--name NAME] [options] FILE...\n"
    "\n"
    "Compiles advancing-front meshing rules (README, \"Rule authors\").\n"
    "\n"
    "modes:\n"
    "  --check            parse and prove every rule, in reference position and\n"
    "                     over its tolerances; print 'FILE: N rules ok'\n"
    "  --emit-cpp OUTDIR  also write OUTDIR/NAME_rules.h (inlined matchers) and\n"
    "                     OUTDIR/NAME_rules.cpp (tables); files are rewritten\n"
    "                     only when their content changes. Without --check, a\n"
    "                     rule that fails only over its tolerances is a warning\n"
    "options:\n"
    "  --name NAME        rule set name for --emit-cpp with one FILE (default:\n"
    "                     each FILE's stem)\n"
    "  --proof-class N    prove every rule over the tolerances of quality class N\n"
    "                     (default 1; they grow by 1 + widen*(N-1))\n"
    "  -Werror            treat warnings as errors\n"
    "  --quiet            print diagnostics only\n"
    "  --help, --version\n";

bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  text = ss.str();
  return true;
}

// Writes `text` to `path` unless the file already holds exactly that (so the
// build does not recompile what did not change); via a temporary and rename.
bool write_if_changed(const std::string& path, const std::string& text) {
  std::string old;
  if (read_file(path, old) && old == text) return true;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!(out << text)) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

// Parses, builds, plans and checks one file. Returns true if it has no
// errors (and, with -Werror, no warnings).
// With `check` the proofs over the tolerance region are errors, else
// warnings (checker.h).
bool compile(const std::string& path, bool check, bool werror, int proof_class,
             rulec::RuleFileRecord& rec) {
  rulec::Diagnostics diag(path, std::cerr);
  std::string text;
  if (!read_file(path, text)) {
    std::cerr << "rulec: error: cannot read '" << path << "': " << std::strerror(errno) << "\n";
    return false;
  }
  diag.set_source(text);
  rulec::Driver drv(diag);
  if (!drv.parse(text)) return false;
  rec.path = path;
  const bool built = rulec::build_records(drv.file, diag, rec);
  for (rulec::RuleRecord& r : rec.rules) rulec::make_plan(r);
  const bool checked = rulec::check_rules(rec, diag, check, proof_class);
  if (built && checked && rec.rules.empty()) diag.error({1, 1}, "the file defines no rules");
  return diag.errors() == 0 && (!werror || diag.warnings() == 0);
}

}  // namespace

int main(int argc, char** argv) {
  bool check = false, werror = false, quiet = false;
  int proof_class = rulec::kDefaultProofClass;
  std::string outdir, name;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--version") {
      std::cout << "rulec " << MESHER_VERSION << "\n";
      return 0;
    } else if (a == "--check") {
      check = true;
    } else if (a == "--emit-cpp" || a == "--name") {
      if (i + 1 >= argc) {
        std::cerr << "rulec: error: " << a << " needs an argument\n" << kUsage;
        return 2;
      }
      (a == "--name" ? name : outdir) = argv[++i];
    } else if (a == "--proof-class") {
      char* end = nullptr;
      const long n = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : 0;
      if (i + 1 >= argc || *end != '\0' || n < 1 || n > 1000) {
        std::cerr << "rulec: error: --proof-class needs a class from 1 to 1000\n" << kUsage;
        return 2;
      }
      proof_class = static_cast<int>(n);
      ++i;
    } else if (a == "-Werror") {
      werror = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "rulec: error: unknown option '" << a << "'\n" << kUsage;
      return 2;
    } else {
      files.push_back(a);
    }
  }
  if (!check && outdir.empty()) {
    std::cerr << "rulec: error: say --check or --emit-cpp OUTDIR\n" << kUsage;
    return 2;
  }
  if (files.empty()) {
    std::cerr << "rulec: error: no rule file given\n" << kUsage;
    return 2;
  }
  if (!name.empty() && files.size() != 1) {
    std::cerr << "rulec: error: --name goes with exactly one rule file\n";
    return 2;
  }
  // Compile everything first: on any error nothing is written.
  int failed = 0;
  std::vector<rulec::RuleFileRecord> recs(files.size());
  for (size_t i = 0; i < files.size(); ++i) {
    if (!compile(files[i], check, werror, proof_class, recs[i])) {
      ++failed;
      continue;
    }
    if (!quiet) std::cout << files[i] << ": " << recs[i].rules.size() << " rules ok\n";
  }
  if (failed || outdir.empty()) return failed ? 1 : 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string set = name.empty() ? std::filesystem::path(files[i]).stem().string() : name;
    std::ostringstream h, cpp;
    rulec::MatcherEmitter(recs[i], set).run(h);
    rulec::TableEmitter(recs[i], set).run(cpp);
    std::error_code ec;
    std::filesystem::create_directories(outdir, ec);
    const std::string base = outdir + "/" + set + "_rules";
    if (!write_if_changed(base + ".h", h.str()) || !write_if_changed(base + ".cpp", cpp.str())) {
      std::cerr << "rulec: error: cannot write '" << base << ".{h,cpp}'\n";
      return 2;
    }
  }
  return failed ? 1 : 0;
}
