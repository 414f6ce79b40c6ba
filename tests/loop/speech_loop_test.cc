// Speech beside the glove, in simulated time over the synthetic corridor (tests/support/
// sim_time_rig.h): the runner's LoopHost with a speech channel that plays into memory, ticked
// with the rig, so what was said and when is the same every run.
#include <gtest/gtest.h>

#include <map>

#include "core/protocol/controller_protocol.h"
#include "core/speech/speaker.h"
#include "tests/support/sim_time_rig.h"

namespace lintel::loop {
namespace {

using speech::SpeechReport;
using testing::SimTimeRig;

struct Spoken {
  explicit Spoken(const DetectorParams& p) {
    auto out = std::make_unique<speech::MemoryOut>();
    memory = out.get();
    std::vector<std::unique_ptr<speech::AudioOut>> outs;
    outs.push_back(std::move(out));
    std::string e;
    channel = std::make_unique<speech::SpeechChannel>(
        speech::ChannelOptionsFor(p.notify, speech::BuiltInPhrases(p.notify.language)),
        speech::OpenEspeak(&e), std::move(outs));
  }
  speech::MemoryOut* memory;
  std::unique_ptr<speech::SpeechChannel> channel;
};

// The corridor in simulated time with `speech` as its host's speaker.
struct SpeakingRig {
  explicit SpeakingRig(const DetectorParams& p) : rig("corridor", p), speech(p) {
    rig.host().SetSpeaker(speech.channel.get());
  }
  SimTimeRig rig;
  Spoken speech;
};

DetectorParams WithSpeech(bool glove = true) {
  DetectorParams p;
  p.notify.speech = true;
  p.notify.glove = glove;
  return p;
}

std::vector<const SpeechReport*> Of(const SimTimeRig& rig, SpeechReport::Kind k) {
  std::vector<const SpeechReport*> r;
  for (const auto& s : rig.spoken())
    if (s.kind == k) r.push_back(&s);
  return r;
}

TEST(SpeechLoop, EveryAnnouncedDoorwayIsSpokenOnceInTheTablesWords) {
  const DetectorParams p = WithSpeech();
  SpeakingRig s(p);
  SimTimeRig& rig = s.rig;
  rig.Run(60);
  std::vector<const AnnounceEvent*> announced;
  std::vector<double> at;
  for (const LoopEvent& e : rig.events())
    if (const auto* a = e.As<AnnounceEvent>()) {
      announced.push_back(a);
      at.push_back(e.time_s);
    }
  ASSERT_GE(announced.size(), 3u);
  EXPECT_GT(rig.glove_packets(), 0);  // the glove as before
  // Each announcement becomes exactly one phrase begun (or is accounted for as dropped), in
  // the words the phrase table makes of the announcement.
  const auto& table = speech::BuiltInPhrases(p.notify.language);
  std::map<double, int> begun_at;  // decision time -> phrases begun for it
  for (const SpeechReport* r : Of(rig, SpeechReport::Kind::kBegun)) ++begun_at[r->u.decided_s];
  int spoken_now = 0;
  for (size_t i = 0; i < announced.size(); ++i) {
    const AnnounceEvent& a = *announced[i];
    bool accounted = false;
    for (const auto& r : rig.spoken()) {
      if (r.u.doorway != a.doorway || r.u.decided_s != at[i]) continue;
      accounted = true;
      if (r.kind == SpeechReport::Kind::kBegun && r.time_s == at[i]) {
        EXPECT_EQ(r.text, speech::DoorwayPhrase(table, {a.distance_m, a.bearing_deg, a.width_m}));
        ++spoken_now;
      }
    }
    EXPECT_TRUE(accounted) << "announcement of doorway " << a.doorway << " at " << at[i];
    EXPECT_LE(begun_at[at[i]], 1) << "doorway " << a.doorway << " spoken twice";
  }
  EXPECT_GE(spoken_now, 1);
  // Nothing is said of a doorway the chair has passed, and everything said was heard whole or
  // cut for a reason.
  for (const SpeechReport* r : Of(rig, SpeechReport::Kind::kBegun))
    EXPECT_FALSE(r->u.PassedBy(r->time_s)) << r->text;
  // News of a doorway that comes while its older phrase is said cuts it (the corridor's class
  // changes, mid -> near, come while the mid phrase plays); the newer is begun at once.
  int superseded = 0;
  for (const SpeechReport* r : Of(rig, SpeechReport::Kind::kCut)) {
    EXPECT_FALSE(r->why.empty());
    if (r->why != speech::DropWhyText(speech::DropWhy::kSuperseded)) continue;
    ++superseded;
    bool next = false;
    for (const SpeechReport* b : Of(rig, SpeechReport::Kind::kBegun))
      next |= b->u.doorway == r->u.doorway && b->time_s == r->time_s && b->u.id > r->u.id;
    EXPECT_TRUE(next) << r->text;
  }
  EXPECT_GE(superseded, 1);
  for (const auto& c : s.speech.memory->clips()) EXPECT_GT(c.samples.size(), 0u) << c.text;
}

TEST(SpeechLoop, AWithdrawnDoorwayIsTakenBackAndNotSpokenAfter) {
  const DetectorParams p = WithSpeech();
  // A clean run: the first doorway announced and verified again later, at t1 and t2.
  double t1 = 0, t2 = 0;
  {
    SimTimeRig clean("corridor", p);
    std::map<int, double> announced;
    while (!clean.done() && t2 == 0) {
      const size_t seen = clean.events().size();
      clean.Tick();
      for (size_t i = seen; i < clean.events().size(); ++i) {
        const LoopEvent& e = clean.events()[i];
        if (const auto* a = e.As<AnnounceEvent>()) announced.emplace(a->doorway, e.time_s);
        if (const auto* v = e.As<VerifyEvent>(); v && v->verified && v->doorway &&
                                                 announced.count(*v->doorway) && !v->with_track &&
                                                 e.time_s > announced[*v->doorway] + 0.5) {
          t1 = announced[*v->doorway];
          t2 = e.time_s;
        }
      }
    }
  }
  ASSERT_GT(t2, 0);
  // The same run, with the camera blind to the stripe (sunlight) from just after t1: the
  // doorway's second verification finds no wall, and what was said of it is taken back.
  SpeakingRig s(p);
  SimTimeRig& rig = s.rig;
  while (rig.now() < t1 + 0.05) rig.Tick();
  rig.HideStripeUntil(t2 + 2);
  while (rig.now() < t2 + 4) rig.Tick();
  std::map<int, double> withdrawn;  // doorway -> when
  for (const LoopEvent& e : rig.events())
    if (const auto* w = e.As<WithdrawEvent>()) withdrawn.emplace(w->doorway, e.time_s);
  ASSERT_FALSE(withdrawn.empty());
  bool taken_back = false;
  for (const SpeechReport* r : Of(rig, SpeechReport::Kind::kBegun)) {
    taken_back |=
        r->text == "doorway no longer confirmed" && r->time_s >= withdrawn.begin()->second;
    if (!r->u.doorway || !withdrawn.count(*r->u.doorway)) continue;
    // Begun after the withdrawal only for news decided after it (confirmed again).
    if (r->time_s >= withdrawn[*r->u.doorway]) {
      EXPECT_GE(r->u.decided_s, withdrawn[*r->u.doorway]) << r->text;
    }
  }
  EXPECT_TRUE(taken_back);
}

TEST(SpeechLoop, ASafetyMessagePreemptsTheDoorwayBeingSpoken) {
  DetectorParams p = WithSpeech();
  p.notify.rate_wpm = 80;  // long phrases: the stall comes while one is said
  SpeakingRig s(p);
  SimTimeRig& rig = s.rig;
  while (!rig.done() && Of(rig, SpeechReport::Kind::kBegun).empty()) rig.Tick();
  ASSERT_FALSE(Of(rig, SpeechReport::Kind::kBegun).empty());
  for (int i = 0; i < 20; ++i) rig.Tick();  // 0.1 s into the phrase
  rig.StallCameraUntil(rig.now() + 2.5);
  rig.Run(4);
  const auto cut = Of(rig, SpeechReport::Kind::kCut);
  ASSERT_FALSE(cut.empty());
  EXPECT_EQ(cut[0]->why, speech::DropWhyText(speech::DropWhy::kCutBySafety));
  const auto begun = Of(rig, SpeechReport::Kind::kBegun);
  ASSERT_GE(begun.size(), 2u);
  EXPECT_EQ(begun[1]->text, "camera stopped");
  EXPECT_EQ(begun[1]->time_s, cut[0]->time_s);  // at once
}

TEST(SpeechLoop, TheLaserFaultAndTheEmergencyStopAreSaid) {
  const DetectorParams p = WithSpeech();
  SpeakingRig s(p);
  SimTimeRig& rig = s.rig;
  rig.Run(1);
  // "Laser 1" arriving at the controller without the host's command: switched off, a fault.
  const auto on = protocol::Encode(protocol::Laser(true));
  rig.InjectTowardsController({on.begin(), on.end()});
  rig.Run(3);
  rig.controller().EmergencyStop(rig.now());
  rig.Run(3);
  std::vector<std::string> said;
  for (const SpeechReport* r : Of(rig, SpeechReport::Kind::kBegun))
    if (r->u.priority == speech::Priority::kSafety) said.push_back(r->text);
  ASSERT_EQ(said.size(), 2u);
  EXPECT_EQ(said[0], "laser fault, laser off");
  EXPECT_EQ(said[1], "emergency stop");
}

TEST(SpeechLoop, SpeechAloneTellsTheDoorwaysAndTheGloveHearsNothing) {
  const DetectorParams p = WithSpeech(/*glove=*/false);
  SpeakingRig s(p);
  SimTimeRig& rig = s.rig;
  rig.Run(60);
  EXPECT_EQ(rig.glove_packets(), 0);
  ASSERT_FALSE(rig.told().empty());
  for (const GloveNews& n : rig.told()) EXPECT_FALSE(n.glove);
  EXPECT_FALSE(Of(rig, SpeechReport::Kind::kBegun).empty());
}

TEST(SpeechLoop, WithoutSpeechTheLoopDecidesAsBefore) {
  // The glove's decisions with speech on are those without it, on a scene without trap
  // withdrawals (a withdrawn doorway is re-announced with speech on: it was taken back aloud).
  DetectorParams off;
  SimTimeRig a("corridor", off);
  a.Run(60);
  const DetectorParams on = WithSpeech();
  SpeakingRig with(on);
  SimTimeRig& b = with.rig;
  b.Run(60);
  bool withdrawals = false;
  for (const LoopEvent& e : b.events()) withdrawals |= e.As<WithdrawEvent>() != nullptr;
  if (withdrawals) GTEST_SKIP() << "the corridor had a withdrawal: decisions may differ";
  ASSERT_EQ(a.told().size(), b.told().size());
  for (size_t i = 0; i < a.told().size(); ++i) {
    EXPECT_EQ(a.told()[i].announcement.doorway, b.told()[i].announcement.doorway);
    EXPECT_EQ(a.told()[i].time_s, b.told()[i].time_s);
  }
}

}  // namespace
}  // namespace lintel::loop
