// check_card_svg FILE.svg: prints the checker's report; exit 0 valid and rigid, 1 invalid,
// 3 valid but not rigid, 2 unreadable (or bad usage).
#include "SvgChecker.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.svg\n", argv[0]);
    return 2;
  }
  const origamic::checker::CheckResult result = origamic::checker::checkCardSvgFile(argv[1]);
  std::fputs(origamic::checker::formatReport(result).c_str(), stdout);
  if (!result.readable) return 2;
  if (!result.valid) return 1;
  return result.rigid ? 0 : 3;
}
