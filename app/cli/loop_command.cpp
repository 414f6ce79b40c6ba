// `lintel --no-gui loop`: the closed loop as it runs on the chair (app/cli/loop_session.h).
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/loop_session.h"

namespace lintel {

int RunLoop(const LoopArgs& o, const Config& given) {
  if (!o.replay_file.empty()) return RunReplay(o, given);
  LoopSession session(o);
  if (const int code = session.SetUp(given); code != kExitOk) return code;
  while (!InterruptRequested() && session.Tick()) {
  }
  return session.Finish();
}

}  // namespace lintel
