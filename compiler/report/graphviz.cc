#include "compiler/report/graphviz.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace vrpc::report {

namespace {

/// A temporary file removed when it goes out of scope.
struct TempFile {
  std::string path;
  explicit TempFile(const char* stem) {
    const char* dir = std::getenv("TMPDIR");
    path = std::string(dir && *dir ? dir : "/tmp") + "/" + stem + "-XXXXXX";
    std::vector<char> buf(path.begin(), path.end());
    buf.push_back('\0');
    int fd = ::mkstemp(buf.data());
    if (fd < 0)
      throw DotError("cannot create a temporary file in " + path + ": " + std::strerror(errno));
    ::close(fd);
    path = buf.data();
  }
  ~TempFile() { ::unlink(path.c_str()); }
  std::string read() const {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
};

}  // namespace

std::string run_dot(std::string_view dot_text, std::string_view format) {
  if (format != "svg" && format != "png" && format != "pdf")
    throw DotError("unknown graphviz output format '" + std::string(format) +
                   "'; formats are svg, png, pdf");
  TempFile in("vrpc-dot-in"), out("vrpc-dot-out"), err("vrpc-dot-err");
  {
    std::ofstream f(in.path, std::ios::binary);
    f << dot_text;
    if (!f) throw DotError("cannot write " + in.path);
  }
  std::string fmt = "-T" + std::string(format), o = "-o" + out.path;
  std::vector<char*> argv = {const_cast<char*>("dot"), fmt.data(), o.data(), in.path.data(),
                             nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.path.c_str(), O_WRONLY | O_TRUNC,
                                   0);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, "dot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc == ENOENT)
    throw DotError(
        "the 'dot' program of graphviz was not found on PATH; install graphviz "
        "(apt-get install graphviz) to draw automata");
  if (rc != 0) throw DotError(std::string("cannot run 'dot': ") + std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw DotError(std::string("waiting for 'dot': ") + std::strerror(errno));
  if (WIFSIGNALED(status))
    throw DotError("'dot' was killed by signal " + std::to_string(WTERMSIG(status)));
  if (WEXITSTATUS(status) != 0) {
    std::string e = err.read();
    while (!e.empty() && (e.back() == '\n' || e.back() == '\r')) e.pop_back();
    // posix_spawnp may report a missing program through the child (exit 127).
    if (WEXITSTATUS(status) == 127 && e.empty())
      throw DotError(
          "the 'dot' program of graphviz was not found on PATH; install graphviz "
          "(apt-get install graphviz) to draw automata");
    throw DotError("'dot' failed (exit " + std::to_string(WEXITSTATUS(status)) + ")" +
                   (e.empty() ? "" : ": " + e));
  }
  return out.read();
}

std::string strip_svg_prolog(std::string_view svg) {
  std::size_t at = svg.find("<svg");
  std::string s(at == std::string_view::npos ? svg : svg.substr(at));
  // Drop graphviz's comments (<!-- ... -->) inside.
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    std::size_t c = s.find("<!--", i);
    if (c == std::string::npos) {
      out += s.substr(i);
      break;
    }
    out += s.substr(i, c - i);
    std::size_t e = s.find("-->", c + 4);
    if (e == std::string::npos) break;
    i = e + 3;
    if (i < s.size() && s[i] == '\n') ++i;
  }
  return out;
}

}  // namespace vrpc::report
