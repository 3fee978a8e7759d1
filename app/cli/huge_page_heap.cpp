#include <cstdlib>
#include <string>

#include <unistd.h>

#include "cli/cli.h"

namespace kp::cli {

// glibc's malloc puts its heap on transparent huge pages only when the glibc.malloc.hugetlb
// tunable is set as the process starts (the kernel's THP is "madvise" on Debian). Reading or
// exporting a large session is almost all small allocations: with it, a session of 200k key
// poses exports in 1.3 s of CPU instead of 2.3-3.3 s (bench/README.md, "Large sessions"). So the
// tool starts itself once more with the tunable added; KP_MALLOC_TUNED marks the second start
// (and, set by hand, turns this off). If the exec fails, it simply runs as it is.
void restart_with_huge_page_heap(char** argv) {
  if (std::getenv("KP_MALLOC_TUNED")) return;
  const char* old = std::getenv("GLIBC_TUNABLES");
  std::string tunables = old ? old : "";
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0 || setenv("KP_MALLOC_TUNED", "1", 1) != 0)
    return;
  execv("/proc/self/exe", argv);
  // Still here: run without it, the environment as it was.
  if (old)
    setenv("GLIBC_TUNABLES", old, 1);
  else
    unsetenv("GLIBC_TUNABLES");
}

}  // namespace kp::cli
