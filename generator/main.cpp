// ttbgen: the model compiler. One pipeline of named stages:
//   load (Lua model file -> Model)  ->  derive (Euler–Lagrange)  ->
//   optimise and emit (C source and header)  ->  verify (compile, check).
// Usage: ttbgen MODEL.lua --out DIR [--so] [--lib LIBDIR] [--include DIR] [--arg NAME=VALUE]...
#include <dirent.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

#include "blame.h"
#include "emit.h"
#include "ttb_blocks.h"
#include "ttb_fs.h"
#include "ttb_hash.h"
#include "ttb_interrupt.h"
#include "ttb_names.h"
#include "ttb_number.h"
#include "ttb_registry.h"
#include "ttb_paths.h"
#include "errors.h"
#include "lagrange.h"
#include "watchdog.h"
#include "lua_frontend.h"
#include "progress.h"
#include "verify.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A source or generated file, which must be a regular one (a FIFO would hang).
std::string read_file(const std::string &path) {
  ttb_error err;
  size_t len;
  char *text = ttb_read_regular(path.c_str(), 1L << 30, "file", &len, &err);
  if (!text) throw ttb::Error(err.msg);
  std::string s(text, len);
  std::free(text);
  return s;
}

std::string hex(uint64_t h) {
  char buf[17];
  ttb_hash_hex(h, buf);
  return buf;
}

uint64_t fnv1a(const std::string &text, uint64_t h = TTB_HASH_START) {
  return ttb_hash_bytes(h, text.data(), text.size());
}

// Appends the .lua files under dir and its subfolders (ttb.en1991.hslm is
// ttb/en1991/hslm.lua) to files; names beginning with a dot are skipped.
void find_blocks(const std::string &dir, std::vector<std::string> &files) {
  DIR *d = opendir(dir.c_str());
  if (!d) return;
  while (dirent *e = readdir(d)) {
    std::string n = e->d_name, path = dir + "/" + n;
    struct stat st;
    if (n[0] == '.' || stat(path.c_str(), &st) != 0) continue;
    if (S_ISDIR(st.st_mode))
      find_blocks(path, files);
    else if (n.size() > 4 && n.compare(n.size() - 4, 4, ".lua") == 0)
      files.push_back(path);
  }
  closedir(d);
}

// FNV-1a 64 over the model file, every building block and the generator's own
// sources (TTB_GENERATOR_HASH, taken by CMake): all the emitted code depends on.
std::string source_hash(const std::string &model, const std::string &libdir) {
  std::vector<std::string> files{model};
  find_blocks(libdir + "/ttb", files);
  std::sort(files.begin() + 1, files.end());
  uint64_t h = fnv1a(TTB_GENERATOR_HASH);
  for (const std::string &f : files) h = fnv1a(read_file(f), h);
  return hex(h);
}

// The cache key of a model ttb generates (ttb_blocks.h): the key of its file,
// file_key, extended by every block of the user's it loaded, as read.
std::string cache_key(const std::string &file_key, const ttb::Model &model) {
  uint64_t h = ttb_block_key_start(file_key.c_str());
  for (const ttb::UserBlock &b : model.blocks) h = ttb_block_key(h, b.rel.c_str(), b.path.c_str(), b.content);
  return hex(h);
}

// Makes the output folder dir (one level) unless it is there, and makes sure
// it is a folder this process can write in: before any work is done.
void prepare_out(const std::string &dir) {
  struct stat st;
  if (mkdir(dir.c_str(), 0777) != 0 && errno != EEXIST)
    throw ttb::Error("--out " + dir + ": cannot create the folder: " + std::strerror(errno));
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw ttb::Error("--out " + dir + ": not a folder");
  if (access(dir.c_str(), W_OK | X_OK) != 0)
    throw ttb::Error("--out " + dir + ": cannot write in it: " + std::strerror(errno));
}

// The last line of every emitted file: a checksum of all before it, so a hand
// edit shows as clearly as a stale source.
std::string with_checksum(const std::string &text) {
  return text + "/* ttbgen checksum " + hex(fnv1a(text)) + " */\n";
}

// generated/<model>.c and .h are what this generator makes of the model now:
// their banner names the current source hash and their checksums hold, which
// needs no generation and verification of the model. Returns the problems.
std::string check_fresh(const std::string &model_path, const std::string &libdir,
                        const std::string &dir, const std::string &name) {
  std::string want = source_hash(model_path, libdir), problems;
  for (const char *ext : {".c", ".h"}) {
    std::string path = dir + "/" + name + ext, text;
    try {
      text = read_file(path);
    } catch (const ttb::Error &) {
      problems += path + ": missing\n";
      continue;
    }
    size_t last = text.rfind("/* ttbgen checksum ", text.size() >= 2 ? text.size() - 2 : 0);
    bool intact = last != std::string::npos &&
                  text.compare(last, std::string::npos, "/* ttbgen checksum " + hex(fnv1a(text.substr(0, last))) + " */\n") == 0;
    if (!intact) problems += path + ": edited by hand or truncated (checksum does not match)\n";
    if (text.find("(sources " + want + ")") == std::string::npos)
      problems += path + ": stale, generated from other sources than " + model_path + " and the generator now\n";
  }
  return problems;
}

void write_atomically(const std::string &path, const std::string &text) {
  ttb_atomic a;
  ttb_error err;
  if (ttb_atomic_open(&a, path.c_str(), &err) != 0) throw ttb::Error(err.msg);
  std::fwrite(text.data(), 1, text.size(), a.fp);
  if (ttb_atomic_commit(&a, &err) != 0) throw ttb::Error(err.msg);
}

// The model's path as the banner names it: models/<file> for a shipped
// model, whatever the working directory, so that generated/ is reproducible.
std::string display_source(const std::string &path, const std::string &libdir) {
  char a[4096], b[4096];
  std::string dir = path.substr(0, path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/'));
  if (dir.empty()) dir = ".";
  if (realpath(dir.c_str(), a) && realpath(libdir.c_str(), b) && std::strcmp(a, b) == 0)
    return "models/" + path.substr(path.find_last_of('/') + 1);
  return path;
}

// The peak resident memory of this process or of its largest child, in MiB.
long peak_mib(int who) {
  struct rusage u;
  return getrusage(who, &u) == 0 ? u.ru_maxrss / 1024 : -1;
}

std::string path_of(void (*get)(char *, size_t)) {
  char buf[4096];
  get(buf, sizeof buf);
  return buf;
}

double env_number(const char *name, double fallback) {
  const char *v = std::getenv(name);
  char *end;
  double d = v && *v ? std::strtod(v, &end) : fallback;
  return v && *v && (*end || !(d >= 0)) ? fallback : d;
}

// The model's end time at its defaults (1 when it names none or it fails).
double duration_at_defaults(const ttb::Model &m) {
  if (!m.has_duration) return 1;
  try {
    GiNaC::ex v = m.duration.subs(ttb::default_values(m), GiNaC::subs_options::no_pattern).evalf();
    double d = GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : 1;
    return std::isfinite(d) && d > 0 ? d : 1;
  } catch (const std::exception &) {
    return 1;
  }
}

// Removes the private folder tmp and what is left of base.* in it.
void forget(const std::string &tmp, const std::string &base) {
  for (const char *ext : {".h", ".c", ".so", ".so.log"}) {
    std::remove((base + ext).c_str());
    ttb_cleanup_drop((base + ext).c_str());
  }
  rmdir(tmp.c_str());
  ttb_cleanup_drop(tmp.c_str());
}

// Writes <name>.c/.h into a private folder of out_dir, compiles and checks
// them there (verify.h), and only then moves them, and with keep_so the
// shared object, into out_dir: nothing unverified reaches it.
ttb::Verified verify_and_write(const ttb::Model &model, const ttb::Equations &eq,
                               const ttb::EmittedModel &code, const std::string &out_dir,
                               const std::string &include_dir, bool keep_so) {
  std::string tmp = out_dir + "/.ttbgen." + std::to_string(getpid());
  ttb::Verified report;
  std::string base = tmp + "/" + model.name, final_base = out_dir + "/" + model.name;
  if (mkdir(tmp.c_str(), 0700) != 0)
    throw ttb::Error(out_dir + ": cannot create a folder to verify in: " + std::strerror(errno));
  ttb_cleanup_add(tmp.c_str());  // an interrupted ttbgen removes it (ttb_interrupt.h)
  setenv("TMPDIR", tmp.c_str(), 1);  // the compiler's temporaries too: in it, never in /tmp
  for (const char *ext : {".h", ".c", ".so", ".so.log"}) ttb_cleanup_add((base + ext).c_str());
  ttb::VerifyOptions vo;
  vo.c_file = base + ".c";
  vo.so_file = base + ".so";
  vo.include_dir = include_dir;
  try {
    std::string header = with_checksum(code.header), source = with_checksum(code.source);
    write_atomically(base + ".h", header);
    write_atomically(vo.c_file, source);
    ttb::progress_line("wrote " + model.name + ".c (" + std::to_string(source.size()) + " bytes) and " +
                       model.name + ".h (" + std::to_string(header.size()) + " bytes)");
    report = ttb::verify_model(model, eq, vo);
    for (const char *ext : {".h", ".c", ".so"})
      if ((keep_so || std::strcmp(ext, ".so") != 0) &&
          std::rename((base + ext).c_str(), (final_base + ext).c_str()) != 0)
        throw ttb::Error(final_base + ext + ": cannot write: " + std::strerror(errno));
  } catch (...) {
    forget(tmp, base);
    throw;
  }
  forget(tmp, base);
  return report;
}

// --arg NAME=VALUE into given (ttb_model_arg_parse); false, with the
// message printed, when malformed or NAME is given twice.
bool add_arg(const char *text, std::map<std::string, double> &given) {
  ttb_model_arg a;
  ttb_error err;
  double v;
  if (ttb_model_arg_parse(text, &a, &err) != 0) {
    std::fprintf(stderr, "ttbgen: %s\n", err.msg);
    return false;
  }
  ttb_number(a.value, &v);
  if (!given.emplace(a.name, v).second) {
    std::fprintf(stderr, "ttbgen: --arg %s: given twice\n", a.name);
    return false;
  }
  return true;
}

int usage(std::ostream &out, int status) {
  out << "usage: ttbgen MODEL.lua --out DIR [--so] [--lib LIBDIR] [--include DIR] [--deps FILE]\n"
         "              [--key HEX] [--arg NAME=VALUE]...\n"
         "       ttbgen MODEL.lua --check DIR   is DIR/<model>.c/.h fresh and untouched?\n"
         "  --out DIR      write DIR/<model>.c and DIR/<model>.h (DIR made when missing,\n"
         "                 its parent must exist; refused before any work otherwise)\n"
         "  --so           keep the verified shared object DIR/<model>.so\n"
         "  --deps FILE    write the user's blocks the model loaded, one relative path\n"
         "                 (my/block) a line\n"
         "  --key HEX      the cache key of the model file (ttb's cache): the descriptor's\n"
         "                 hash is then this key extended by the user's blocks\n"
         "  --arg NAME=VALUE  the value of the model's arg(\"NAME\", default, ...), a decimal\n"
         "                 number (repeatable); a NAME the model declares no arg() for is refused\n"
         "  --lib LIBDIR   building-block library (holds ttb/*.lua), default $TTB_LIB or\n"
         "                 " << path_of(ttb_library_path) << "\n"
         "  --include DIR  folder of ttb_model.h, default " << path_of(ttb_include_path) << "\n"
         "  --max-seconds S  stop after S s of CPU time (default $TTB_GEN_MAX_SECONDS or 120)\n"
         "  --max-memory M   stop beyond M MiB of memory (default $TTB_GEN_MAX_MEMORY or 4096)\n"
         "A generation that runs longer than $TTB_PROGRESS_SECONDS (default 2; 0: always)\n"
         "reports its stages on stderr as it goes: \"ttbgen: [T s] derived 112 equations\n"
         "in 0.02 s\", the C emitted so far, \"compiling 118 KB of C\", ...\n"
         "The model file and its blocks are untrusted: they run in a Lua sandbox with an\n"
         "instruction budget and a 1 GiB heap, must be regular files, and an expression\n"
         "that grows exponentially written out (a subexpression nested in itself) is refused.\n";
  return status;
}

}  // namespace

int main(int argc, char **argv) {
  std::string model_path, out_dir, check_dir, deps_file, file_key, libdir = path_of(ttb_library_path),
                                               include_dir = path_of(ttb_include_path);
  bool keep_so = false;
  std::map<std::string, double> given;
  double max_seconds = env_number("TTB_GEN_MAX_SECONDS", 120);
  double max_memory = env_number("TTB_GEN_MAX_MEMORY", 4096);
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_dir = argv[++i];
    else if (a == "--lib" && i + 1 < argc) libdir = argv[++i];
    else if (a == "--include" && i + 1 < argc) include_dir = argv[++i];
    else if (a == "--so") keep_so = true;
    else if (a == "--deps" && i + 1 < argc) deps_file = argv[++i];
    else if (a == "--key" && i + 1 < argc) file_key = argv[++i];
    else if (a == "--arg" && i + 1 < argc) {
      if (!add_arg(argv[++i], given)) return usage(std::cerr, 2);
    }
    else if ((a == "--max-seconds" || a == "--max-memory") && i + 1 < argc) {
      char *end;
      double v = std::strtod(argv[++i], &end);
      if (*end || !(v >= 0 && v < 1e9)) return usage(std::cerr, 2);
      (a == "--max-seconds" ? max_seconds : max_memory) = v;
    }
    else if (a == "--check" && i + 1 < argc) check_dir = argv[++i];
    else if (a == "-h" || a == "--help") return usage(std::cout, 0);
    else if (model_path.empty() && a[0] != '-') model_path = a;
    else return usage(std::cerr, 2);
  }
  if (model_path.empty() || (out_dir.empty() == check_dir.empty())) return usage(std::cerr, 2);
  ttb::set_limits(model_path, max_seconds, size_t(max_memory));
  ttb_interrupt_install();
  try {
    if (!check_dir.empty()) {
      std::string base = model_path.substr(model_path.find_last_of('/') + 1);
      std::string problems = check_fresh(model_path, libdir, check_dir, base.substr(0, base.rfind(".lua")));
      std::fputs(problems.empty() ? ("ttbgen: " + check_dir + "/" + base.substr(0, base.rfind(".lua")) +
                                     ".c/.h are fresh\n").c_str()
                                  : problems.c_str(),
                 problems.empty() ? stdout : stderr);
      return problems.empty() ? 0 : 1;
    }
    prepare_out(out_dir);
    auto t0 = Clock::now();
    ttb::progress_start();
    ttb::Model model = ttb::load_model(model_path, libdir, given);
    model.source = display_source(model_path, libdir);
    ttb::suspect_largest(model);
    double t_load = seconds_since(t0), t_derive = 0, t_emit = 0, t_verify = 0;
    ttb::progress_done("loaded model " + model.name + ": " + std::to_string(model.coords.size()) +
                       " coordinates, " + std::to_string(model.params.size()) + " parameters",
                       t_load);
    ttb::Equations eq;
    ttb::EmittedModel code;
    ttb::Verified report;
    try {
      auto t1 = Clock::now();
      ttb::set_stage("derive");
      eq = ttb::derive(model);
      t_derive = seconds_since(t1);
      ttb::progress_done("derived " + std::to_string(eq.f.size()) + " equations", t_derive);
      auto t2 = Clock::now();
      ttb::set_stage("emit");
      code = ttb::emit_model(model, eq, file_key.empty() ? source_hash(model_path, libdir)
                                                          : cache_key(file_key, model));
      t_emit = seconds_since(t2);
      ttb::progress_done("emitted " + ttb::progress_size(code.source.size() + code.header.size()) + " of C",
                         t_emit);
      auto t3 = Clock::now();
      ttb::set_stage("verify");
      report = verify_and_write(model, eq, code, out_dir, include_dir, keep_so);
      t_verify = seconds_since(t3);
      ttb::progress_done("verified against GiNaC and finite differences", t_verify - report.compile_seconds);
    } catch (const std::bad_alloc &) {
      throw ttb::Error(model_path + ": " + ttb::out_of_memory(size_t(max_memory)));
    } catch (const std::exception &e) {
      // A model the stages cannot evaluate: name the line it comes from.
      std::string culprit = ttb::blame(model, duration_at_defaults(model), 3);
      std::string what = e.what();
      if (!culprit.empty()) throw ttb::Error(culprit + "\n  (" + what.substr(0, what.find('\n')) + ")");
      if (dynamic_cast<const ttb::Error *>(&e)) throw;
      throw ttb::Error(model_path + ": " + e.what());
    }
    if (!deps_file.empty()) {
      std::string list;
      for (const ttb::UserBlock &b : model.blocks) list += b.rel + "\n";
      write_atomically(deps_file, list);
    }
    std::printf("ttbgen: %s: %zu coordinates, %zu parameters, %zu outputs, mass %s%s\n",
                model.name.c_str(), model.coords.size(), model.params.size(), model.outputs.size(),
                ttb_mass_kind_name(ttb_mass_kind(eq.mass_kind)),
                eq.low_rank ? (" (M0 + V V^T, rank " + std::to_string(eq.V.size()) + ")").c_str() : "");
    std::printf("ttbgen: operations:");
    for (auto &[fn, ops] : code.operations) std::printf(" %s %ld,", fn.c_str(), ops);
    std::printf(" work %d\n", code.nwork);
    std::printf("ttbgen: %s\n", report.report.c_str());
    std::printf("ttbgen: time: load %.3f s, derive %.3f s, emit %.3f s, verify %.3f s (compile %.3f s), "
                "total %.3f s\n", t_load, t_derive, t_emit, t_verify, report.compile_seconds,
                seconds_since(t0));
    std::printf("ttbgen: code: %zu bytes; peak memory: generator %ld MiB, C compiler %ld MiB\n",
                code.source.size() + code.header.size(), peak_mib(RUSAGE_SELF),
                peak_mib(RUSAGE_CHILDREN));
    return 0;
  } catch (const std::bad_alloc &) {
    std::fprintf(stderr, "ttbgen: %s: %s\n", model_path.c_str(), ttb::out_of_memory(size_t(max_memory)).c_str());
    return 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "ttbgen: %s\n", e.what());
    return 1;
  }
}
