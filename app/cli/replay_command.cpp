// `lintel --no-gui loop --replay FILE`: a recorded session through the loop again, step by
// step with the recorded inputs and the recorded config, to the same decisions.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/cli/commands.h"
#include "core/loop/doorway_loop.h"
#include "core/record/recording.h"
#include "core/util/utf8.h"

namespace lintel {

int RunReplay(const LoopArgs& o, const Config&) {
  std::string error;
  bool damaged = false;
  auto reader = loop::RecordingReader::Open(o.replay_file, &error, &damaged);
  if (!reader) {
    std::cerr << "lintel: " << error << "\n";
    return damaged ? kExitPartial : kExitCannotOpen;
  }
  const loop::RecordingHeader& h = reader->header();
  const ConfigLoad load = ParseConfig(h.config_json, o.replay_file + " (its config)", Config{});
  if (!load.config || !load.config->calibration) {
    std::cerr << "lintel: "
              << (load.errors.empty() ? o.replay_file + ": the config has no calibration"
                                      : load.errors.front())
              << "\n";
    return kExitPartial;  // the recording is there, but what it holds is damaged
  }
  OutputFile log;
  if (!o.log_file.empty() && !log.Open(o.log_file, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  loop::DoorwayLoop machine(load.config->detector, load.config->calibration->model);
  int steps = 0, frames = 0, packets = 0, announcements = 0;
  std::printf("lintel replay: %s (recorded from %s)\n", o.replay_file.c_str(), h.source.c_str());
  for (;;) {
    auto record = reader->Next(&error);
    if (!record) break;
    if (std::holds_alternative<loop::RecordedPacket>(*record)) {
      ++packets;
      continue;
    }
    if (const auto* sp = std::get_if<loop::RecordedSpeech>(&*record)) {
      if (sp->what == "begun")
        std::printf("%7.2f s  said \"%s\"\n", sp->time_s - h.t0, sp->text.c_str());
      continue;
    }
    const loop::StepInput& in = std::get<loop::StepInput>(*record);
    ++steps;
    frames += in.frame.has_value();
    const loop::StepOutput out = machine.Step(in);
    for (const loop::LoopEvent& e : out.events) {
      nlohmann::json j = e.ToJson();
      j["t"] = e.time_s - h.t0;
      if (log.is_open()) log.Write(JsonText(j) + "\n");
    }
    if (out.announcement) {
      ++announcements;
      std::printf("%7.2f s  %s\n", out.announcement->time_s - h.t0,
                  out.announcement->Text().c_str());
    }
  }
  std::printf("%d steps, %d frames, %d packets, %d announcements\n", steps, frames, packets,
              announcements);
  std::string write_error;
  if (log.is_open() && !log.Commit(&write_error)) {
    std::cerr << "lintel: " << write_error << "\n";
    return kExitCannotOpen;
  }
  if (!error.empty()) {
    std::cerr << "lintel: " << error << " (replayed up to there)\n";
    return kExitPartial;
  }
  return kExitOk;
}

}  // namespace lintel
