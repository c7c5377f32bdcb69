#include "output_folder.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_checks.hpp"
#include "run_info.hpp"

namespace activemap::app {

namespace fs = std::filesystem;

namespace {
// The exit statuses of app/commands.hpp (not included: it pulls in every room's headers).
constexpr int kExitOk = 0, kExitFailure = 1, kExitBadInput = 2;

// --- the signal side: fixed buffers, async-signal-safe calls only --------------------------
char g_stage_path[PATH_MAX];   // absolute
char g_doomed_path[PATH_MAX];  // <stage>.removing: the stage renamed away before removal
std::atomic<bool> g_stage_set{false};
std::atomic<pid_t> g_owner{
    0};  // forked workers (bench) inherit the handler: only the owner removes

struct Dirent64 {  // the kernel's linux_dirent64
  uint64_t d_ino;
  int64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[256];
};

// Removes parent_fd/name, a file or a folder tree, with openat/getdents64/unlinkat only.
bool remove_tree_at(int parent_fd, const char* name, int depth) {
  if (unlinkat(parent_fd, name, 0) == 0) return true;
  if (errno == ENOENT) return true;
  if (depth > 32) return false;
  const int fd = openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  alignas(8) char buf[1024];
  for (int pass = 0; pass < 16; ++pass) {  // again after removals: getdents over a changing folder
    bool removed = false;
    lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        const auto* d = reinterpret_cast<const Dirent64*>(buf + off);
        off += d->d_reclen;
        if (std::strcmp(d->d_name, ".") == 0 || std::strcmp(d->d_name, "..") == 0) continue;
        if (remove_tree_at(fd, d->d_name, depth + 1)) removed = true;
      }
    }
    if (!removed) break;
  }
  close(fd);
  return unlinkat(parent_fd, name, AT_REMOVEDIR) == 0 || errno == ENOENT;
}

void on_signal(int sig) {
  const int saved = errno;
  if (g_stage_set.load() && getpid() == g_owner.load()) {
    g_stage_set = false;
    // Renamed first: the command's other threads cannot add files to it any more.
    // Again if a thread still writing made the folder anew meanwhile.
    for (int attempt = 0; attempt < 3; ++attempt) {
      const char* victim = rename(g_stage_path, g_doomed_path) == 0 ? g_doomed_path : g_stage_path;
      remove_tree_at(AT_FDCWD, victim, 0);
      if (access(g_stage_path, F_OK) != 0) break;
    }
  }
  errno = saved;
  struct sigaction sa {};
  sa.sa_handler = SIG_DFL;
  sigemptyset(&sa.sa_mask);
  sigaction(sig, &sa, nullptr);
  raise(sig);  // ends the process by the signal (exit status 128 + sig)
}

void install_handlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    // A signal the caller ignores (nohup, a background job's SIGINT) stays ignored.
    if (sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(s, &sa, nullptr);
  }
}

// --- the active stage (one per process) ----------------------------------------------------
std::optional<OutputStage>& active() {
  static std::optional<OutputStage> s;
  return s;
}
fs::path& display_dir() {  // final_dir as the user spelled it
  static fs::path d;
  return d;
}

void set_active(const OutputStage& s, const fs::path& shown_dir) {
  active() = s;
  display_dir() = shown_dir;
  const std::string stage = s.stage_dir.string(), doomed = stage + ".removing";
  if (doomed.size() < sizeof g_doomed_path) {
    std::memcpy(g_stage_path, stage.c_str(), stage.size() + 1);
    std::memcpy(g_doomed_path, doomed.c_str(), doomed.size() + 1);
    g_owner = getpid();
    g_stage_set = true;
  }
  install_handlers();
}
void clear_active() {
  g_stage_set = false;
  active().reset();
}

std::string errno_text(int e) { return std::strerror(e); }

bool process_alive(long pid) {
  return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

// Stages of dead processes in dir whose names start with prefix (then digits): removed.
void remove_stale_stages(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string rest = n.substr(prefix.size());
    size_t digits = 0;
    while (digits < rest.size() && std::isdigit(static_cast<unsigned char>(rest[digits]))) ++digits;
    if (digits == 0 || digits > 9) continue;
    if (rest.substr(digits) != "" && rest.substr(digits) != ".removing") continue;
    if (process_alive(std::stol(rest.substr(0, digits)))) continue;
    std::error_code rm;
    fs::remove_all(e.path(), rm);
  }
}

// a is b or inside b (both absolute, normal).
bool inside(const fs::path& a, const fs::path& b) {
  auto ai = a.begin(), bi = b.begin();
  for (; bi != b.end(); ++ai, ++bi) {
    if (bi->empty()) continue;  // a trailing separator
    if (ai == a.end() || *ai != *bi) return false;
  }
  return true;
}

fs::path normal_absolute(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) a = fs::absolute(p).lexically_normal();
  if (a.filename().empty() && a.has_parent_path() && a != a.root_path()) a = a.parent_path();
  return a;
}

std::string run_command_of(const fs::path& dir) {
  std::ifstream in(dir / "run.json");
  if (!in) return "";
  try {
    return nlohmann::json::parse(in).value("command", "");
  } catch (const std::exception&) {
    return "";
  }
}

bool empty_folder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec) && !ec;
}

// renameat2(RENAME_EXCHANGE): both paths stay present throughout.
bool exchange(const fs::path& a, const fs::path& b) {
#ifdef SYS_renameat2
  constexpr unsigned kRenameExchange = 2;  // RENAME_EXCHANGE
  return syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), kRenameExchange) == 0;
#else
  (void)a;
  (void)b;
  return false;
#endif
}

// Moves src over dst: files by rename (atomic), folders by exchange (then the old removed).
Status move_over(const fs::path& src, const fs::path& dst) {
  std::error_code ec;
  const bool src_dir = fs::is_directory(src, ec);
  const bool dst_exists = fs::exists(fs::symlink_status(dst, ec));
  if (dst_exists && src_dir && fs::is_directory(dst, ec) && exchange(src, dst)) {
    fs::remove_all(src, ec);
    return Status();
  }
  if (dst_exists && (src_dir || fs::is_directory(dst, ec))) fs::remove_all(dst, ec);
  if (::rename(src.c_str(), dst.c_str()) != 0)
    return Status::failure("cannot move " + src.string() + " to " + dst.string() + ": " +
                           errno_text(errno));
  return Status();
}

// The staged entries moved into dir one by one, run.json last.
Status merge_into(const fs::path& stage, const fs::path& dir) {
  std::vector<fs::path> entries;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(stage, ec)) entries.push_back(e.path());
  if (ec) return Status::failure("cannot read " + stage.string() + ": " + ec.message());
  std::stable_partition(entries.begin(), entries.end(),
                        [](const fs::path& p) { return p.filename() != "run.json"; });
  for (const fs::path& p : entries)
    if (Status st = move_over(p, dir / p.filename()); !st.ok()) return st;
  fs::remove_all(stage, ec);
  return Status();
}

}  // namespace

Result<OutputStage> begin_output(const fs::path& out, OutputKind kind, const std::string& command,
                                 const std::vector<fs::path>& inputs, const std::string& option) {
  if (out.empty())
    return Status::bad_input(option + ": expected " +
                             (kind == OutputKind::file ? "a file" : "a folder") +
                             ", found an empty path");
  std::error_code ec;
  const auto st = fs::status(out, ec);
  OutputStage s;
  s.kind = kind;
  fs::path shown_dir;
  if (kind == OutputKind::folder) {
    if (fs::exists(st) && !fs::is_directory(st))
      return Status::bad_input(option + " " + out.string() + ": expected a folder, found " +
                               path_kind(out.string()));
    s.final_path = normal_absolute(out);
    s.final_dir = s.final_path;
    s.staged_out = s.final_path;
    shown_dir = out;
  } else {
    // An existing folder (or a path ending in /) is the folder; the file is <command>.mp4 in it.
    const bool is_folder = fs::is_directory(st) || out.filename().empty();
    if (fs::exists(st) && !is_folder && !fs::is_regular_file(st))
      return Status::bad_input(option + " " + out.string() +
                               ": expected a file or a folder, found " + path_kind(out.string()));
    const fs::path file = is_folder ? fs::path(command + ".mp4") : out.filename();
    s.final_dir = normal_absolute(
        is_folder ? out : (out.has_parent_path() ? out.parent_path() : fs::path(".")));
    s.final_path = s.final_dir / file;
    shown_dir = is_folder ? out : out.parent_path();
  }
  if (s.final_dir == s.final_dir.root_path())
    return Status::bad_input(option + " " + out.string() +
                             ": expected a folder below /, found the root");
  const fs::path parent = s.final_dir.parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    return Status::bad_input(option + " " + out.string() + ": cannot create the folder " +
                             parent.string() + ": " + (ec ? ec.message() : "a file is in the way"));
  const bool dir_exists = fs::is_directory(s.final_dir, ec);
  if (kind == OutputKind::file && fs::exists(fs::status(s.final_dir, ec)) && !dir_exists)
    return Status::bad_input(option + " " + out.string() + ": " + s.final_dir.string() +
                             " is a file, not a folder");
  // Where the stage goes (beside the folder, or inside it for a file output) and, when it exists,
  // the folder itself must be writable.
  std::vector<fs::path> writable{parent};
  if (dir_exists)
    writable = kind == OutputKind::file ? std::vector<fs::path>{s.final_dir}
                                        : std::vector<fs::path>{parent, s.final_dir};
  for (const fs::path& d : writable)
    if (::access(d.c_str(), W_OK) != 0)
      return Status::bad_input(option + " " + out.string() + ": the folder " + d.string() +
                               " is not writable (" + errno_text(errno) + ")");
  const std::string pid = std::to_string(getpid());
  if (dir_exists && kind == OutputKind::file) {
    const std::string prefix = "." + s.final_path.filename().string() + ".partial-";
    remove_stale_stages(s.final_dir, prefix);
    s.stage_dir = s.final_dir / (prefix + pid);
  } else {
    const std::string name = s.final_dir.filename().string();
    remove_stale_stages(parent, name + ".partial-");
    s.stage_dir = parent / (name + ".partial-" + pid);
  }
  if (kind == OutputKind::folder && dir_exists) {
    // Swap only a folder that holds this command's previous run (or nothing), none of the
    // inputs, and not the current folder.
    const fs::path cwd = normal_absolute(fs::current_path(ec));
    bool holds_input = inside(cwd, s.final_dir);
    for (const fs::path& in : inputs) {
      const fs::path a = normal_absolute(in);
      if (inside(a, s.final_dir))
        holds_input = true;  // bench-merge --out DIR DIR: the shards are in it
    }
    s.swap = !holds_input && (empty_folder(s.final_dir) || run_command_of(s.final_dir) == command);
  }
  s.staged_out = kind == OutputKind::folder ? s.stage_dir : s.stage_dir / s.final_path.filename();
  // The handler knows the stage before it exists: a signal in between removes it all the same.
  set_active(s, shown_dir);
  fs::remove_all(s.stage_dir, ec);
  if (!fs::create_directory(s.stage_dir, ec) || ec) {
    const std::string why = ec.message();
    abandon_output(s);
    return Status::bad_input(option + " " + out.string() + ": cannot create a folder in " +
                             parent.string() + " (" + why + ")");
  }
  return s;
}

Status commit_output(const OutputStage& s) {
  // The handler stays armed through the rename and the swap: a signal before either removes
  // the new set (the old one stays), after it the old one (now at the stage path).
  std::error_code ec;
  if (!fs::exists(s.final_dir, ec)) {
    if (::rename(s.stage_dir.c_str(), s.final_dir.c_str()) == 0) {
      clear_active();
      return Status();
    }
    if (!fs::exists(s.final_dir, ec)) {  // not a folder made meanwhile: a real failure
      const int e = errno;
      clear_active();
      return Status::failure("cannot move " + s.stage_dir.string() + " to " + s.final_dir.string() +
                             ": " + errno_text(e));
    }
  }
  if (s.swap && exchange(s.stage_dir, s.final_dir)) {
    fs::remove_all(s.stage_dir, ec);  // now the old set
    clear_active();
    return Status();
  }
  clear_active();  // entry by entry: a signal from here on leaves the rest to the next run's
                   // clean-up
  return merge_into(s.stage_dir, s.final_dir);
}

void abandon_output(const OutputStage& s) {
  clear_active();
  std::error_code ec;
  fs::remove_all(s.stage_dir, ec);
}

int run_with_output(const std::string& command, fs::path* out, OutputKind kind,
                    const std::function<int()>& run) {
  Result<OutputStage> stage = begin_output(*out, kind, command, existing_paths_on_command_line());
  if (!stage) {
    std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), stage.why().c_str());
    return kExitBadInput;
  }
  const fs::path original = *out;
  *out = stage.value().staged_out;
  int rc = kExitFailure;
  try {
    rc = run();
  } catch (...) {
    *out = original;
    abandon_output(stage.value());
    throw;
  }
  *out = original;
  std::error_code ec;
  const bool finished =
      rc == kExitOk || (rc == kExitFailure && fs::exists(stage.value().stage_dir / "run.json", ec));
  if (!finished) {
    abandon_output(stage.value());
    return rc;
  }
  if (const Status st = commit_output(stage.value()); !st.ok()) {
    std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), st.why().c_str());
    return kExitFailure;
  }
  return rc;
}

fs::path shown_path(const fs::path& p) {
  const auto& s = active();
  if (!s) return p;
  const std::string ps = p.string(), stage = s->stage_dir.string();
  if (ps.rfind(stage, 0) != 0) return p;
  std::string rest = ps.substr(stage.size());
  while (!rest.empty() && rest.front() == '/') rest.erase(rest.begin());
  const fs::path dir = display_dir().empty() ? fs::path(".") : display_dir();
  return rest.empty() ? dir : dir / rest;
}

std::vector<fs::path> existing_paths_on_command_line() {
  std::vector<fs::path> out;
  const auto& argv = command_line();
  for (size_t i = 1; i < argv.size(); ++i) {
    std::string a = argv[i];
    if (argv[i - 1] == "--out" || a.rfind("--out=", 0) == 0) continue;  // the output, not an input
    if (a.rfind("--", 0) == 0) {
      const auto eq = a.find('=');
      if (eq == std::string::npos) continue;
      a = a.substr(eq + 1);
    }
    if (a.empty()) continue;
    std::error_code ec;
    if (fs::exists(fs::symlink_status(a, ec))) out.emplace_back(a);
  }
  return out;
}

}  // namespace activemap::app
