#pragma once
// Exit codes in ranges, as ARCHITECTURE.md documents them.
namespace fabplan::app {
inline constexpr int kExitSolved = 0;       // plan found (validate: plan valid)
inline constexpr int kExitPlanInvalid = 1;  // validate: the plan breaks a rule
inline constexpr int kExitNoPlan = 10;      // no plan exists (with the reason)
inline constexpr int kExitLimit = 11;       // a limit was reached
inline constexpr int kExitBadInput = 20;    // bad input (file, line, reason)
inline constexpr int kExitInternal = 30;    // internal error
inline constexpr int kExitNoViewer = 31;    // view: the program was built without the viewer's bundle
}  // namespace fabplan::app
