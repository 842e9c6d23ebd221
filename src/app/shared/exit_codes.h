// Exit codes of the command line: distinct for bad input and for internal failures.
#pragma once

namespace mm::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 1;     // a file, manifest or argument was wrong: the message says which
inline constexpr int kExitUsage = 2;        // the command line itself did not parse
inline constexpr int kExitInternal = 3;     // a bug or an environment failure (no display, out of memory)
inline constexpr int kExitWriteFailed = 4;  // an output could not be written; earlier files are intact

}  // namespace mm::app
