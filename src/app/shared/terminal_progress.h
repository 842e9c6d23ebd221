// A progress line on standard error for long commands ("[#####.....]  52%  aligning x.amc").
#pragma once

#include <cstdio>
#include <string>

#include "core/base/progress.h"

namespace mm::app {

inline ProgressFn terminalProgress(const char* what) {
  return [what](double f, const std::string& stage) {
    const int width = 30;
    const int filled = static_cast<int>(f * width + 0.5);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.append(static_cast<size_t>(width - filled), '.');
    std::fprintf(stderr, "\r%s [%s] %3d%%  %-40.40s", what, bar.c_str(), static_cast<int>(f * 100 + 0.5),
                 stage.c_str());
    if (f >= 1.0) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

}  // namespace mm::app
