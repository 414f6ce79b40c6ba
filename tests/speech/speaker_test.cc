#include "core/speech/speaker.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "core/util/guarded.h"
#include "tests/support/temp_dir.h"

namespace lintel::speech {
namespace {

namespace fs = std::filesystem;

double Rms(const std::vector<int16_t>& s) {
  double sum = 0;
  for (const int16_t x : s) sum += double(x) * x;
  return s.empty() ? 0 : std::sqrt(sum / double(s.size()));
}

std::unique_ptr<Synthesizer> Voice() {
  std::string e;
  auto v = OpenEspeak(&e);
  EXPECT_TRUE(v) << e;
  return v;
}

TEST(Voice, RendersAudibleSpeechWhoseLengthFollowsTheRate) {
  auto voice = Voice();
  ASSERT_TRUE(voice);
  const std::string text = "doorway on the left, two and a half metres";
  std::string e;
  Audio slow, fast;
  VoiceSettings v;
  v.rate_wpm = 120;
  ASSERT_TRUE(voice->Render(text, v, &slow, &e)) << e;
  v.rate_wpm = 240;
  ASSERT_TRUE(voice->Render(text, v, &fast, &e)) << e;
  EXPECT_GT(Rms(slow.samples), 500);  // 16-bit: clearly not silence
  EXPECT_GT(Rms(fast.samples), 500);
  // Twice the rate, about half the length; and about as long as 8 words at that rate.
  EXPECT_NEAR(slow.seconds() / fast.seconds(), 2.0, 0.4);
  EXPECT_NEAR(fast.seconds(), 8 * 60.0 / 240, 0.5 * 8 * 60.0 / 240);
  v.name = "no-such-voice";
  EXPECT_FALSE(voice->Render(text, v, &fast, &e));
  EXPECT_NE(e.find("no-such-voice"), std::string::npos);
}

// A channel in simulated time with what it played kept in memory.
struct Rig {
  explicit Rig(double max_age_s = 3) {
    auto out = std::make_unique<MemoryOut>();
    memory = out.get();
    std::vector<std::unique_ptr<AudioOut>> outs;
    outs.push_back(std::move(out));
    ChannelOptions o;
    o.max_age_s = max_age_s;
    channel = std::make_unique<SpeechChannel>(o, Voice(), std::move(outs));
  }
  void RunTo(double t) {
    for (; now < t; now += 0.005) channel->Tick(now);
  }
  std::vector<SpeechReport> Take() {
    auto r = channel->TakeReports();
    all.insert(all.end(), r.begin(), r.end());
    return r;
  }
  MemoryOut* memory;
  std::unique_ptr<SpeechChannel> channel;
  std::vector<SpeechReport> all;
  double now = 0;
};

Utterance Door(int id, double t, double distance_m, double bearing_deg = 30) {
  Utterance u;
  u.doorway = id;
  u.decided_s = t;
  u.news = {distance_m, bearing_deg, 0.9};
  u.chair_speed = 0.8;
  return u;
}

TEST(SpeechChannel, SaysADoorwayWholeInItsWords) {
  Rig rig;
  rig.channel->Offer(Door(1, 0, 2.4), 0);
  rig.RunTo(5);
  rig.Take();
  ASSERT_EQ(rig.memory->clips().size(), 1u);
  const Clip& c = rig.memory->clips()[0];
  EXPECT_EQ(c.text, "doorway on the left, two and a half metres");
  EXPECT_TRUE(c.ended);
  EXPECT_FALSE(c.cut);
  EXPECT_GT(Rms(c.samples), 500);
  ASSERT_EQ(rig.all.size(), 2u);
  EXPECT_EQ(rig.all[0].kind, SpeechReport::Kind::kBegun);
  EXPECT_NEAR(rig.all[0].audio_s, c.seconds(), 1e-9);
  EXPECT_EQ(rig.all[1].kind, SpeechReport::Kind::kFinished);
  // Finished when its last sample has played, in the channel's time.
  EXPECT_NEAR(rig.all[1].time_s - rig.all[0].time_s, c.seconds(), 0.006);
}

TEST(SpeechChannel, NewerNewsCutsTheOlderPhraseWhereItHadGot) {
  Rig rig;
  rig.channel->Offer(Door(1, 0, 3.0), 0);
  rig.RunTo(0.5);
  rig.channel->Offer(Door(1, 0.5, 2.0), 0.5);  // a class change half a second in
  rig.RunTo(5);
  ASSERT_EQ(rig.memory->clips().size(), 2u);
  const Clip& old = rig.memory->clips()[0];
  EXPECT_TRUE(old.cut);
  EXPECT_NEAR(old.seconds(), 0.5, 0.01);  // played up to the moment the news came
  EXPECT_EQ(rig.memory->clips()[1].text, "doorway on the left, two metres");
  EXPECT_FALSE(rig.memory->clips()[1].cut);
}

TEST(SpeechChannel, ASafetyMessagePreemptsADoorwayWhichIsSaidAgainAfter) {
  Rig rig;
  rig.channel->Offer(Door(1, 0, 4.0), 0);
  rig.RunTo(0.3);
  Utterance s;
  s.priority = Priority::kSafety;
  s.safety = SafetyMessage::kLaserFault;
  s.decided_s = 0.3;
  rig.channel->Offer(s, 0.3);
  rig.RunTo(8);
  const auto& clips = rig.memory->clips();
  ASSERT_EQ(clips.size(), 3u);
  EXPECT_TRUE(clips[0].cut);
  EXPECT_EQ(clips[1].text, "laser fault, laser off");
  EXPECT_NEAR(clips[1].at_s, 0.3, 1e-9);  // at once, not after the doorway
  // The doorway again, from where it is now (followed at the chair's speed: nearer).
  EXPECT_EQ(clips[2].text.rfind("doorway on the left", 0), 0u) << clips[2].text;
  EXPECT_NE(clips[2].text, clips[0].text);
}

TEST(SpeechChannel, AWithdrawnDoorwayIsTakenBackOnlyIfItWasSaid) {
  Rig rig;
  rig.channel->Offer(Door(1, 0, 4.0), 0);
  rig.channel->Offer(Door(2, 0, 4.5), 0);  // waits behind doorway 1
  rig.RunTo(0.2);
  rig.channel->Withdraw(2, 0.2);  // never said: dropped silently
  rig.channel->Withdraw(1, 0.2);  // being said: cut, then taken back aloud
  rig.RunTo(5);
  rig.Take();
  const auto& clips = rig.memory->clips();
  ASSERT_EQ(clips.size(), 2u);
  EXPECT_TRUE(clips[0].cut);
  EXPECT_EQ(clips[1].text, "doorway no longer confirmed");
  for (const Clip& c : clips) EXPECT_EQ(c.text.find("4.5"), std::string::npos);
  int dropped = 0;
  for (const auto& r : rig.all)
    if (r.kind == SpeechReport::Kind::kDropped && r.u.doorway == 2) ++dropped;
  EXPECT_EQ(dropped, 1);
}

TEST(SpeechChannel, NewsThatWaitedTooLongIsNeverSaid) {
  Rig rig(1.0);
  Utterance s;
  s.priority = Priority::kSafety;
  s.safety = SafetyMessage::kControllerLost;
  rig.channel->Offer(s, 0);
  rig.channel->Offer(Door(1, 0, 6.0), 0);  // waits behind a ~1 s safety message...
  rig.channel->Offer(Door(2, 0, 6.5), 0);  // ...and another doorway: too old by then
  rig.RunTo(6);
  rig.Take();
  std::vector<std::string> said;
  for (const Clip& c : rig.memory->clips()) said.push_back(c.text);
  EXPECT_EQ(said.front(), "controller lost");
  int too_old = 0;
  for (const auto& r : rig.all)
    if (r.kind == SpeechReport::Kind::kDropped && r.why == DropWhyText(DropWhy::kTooOld)) ++too_old;
  EXPECT_GE(too_old, 1);
  EXPECT_LE(said.size(), 2u);
}

TEST(SpeechOutputs, AWavFolderKeepsEachPhraseAsPlayed) {
  test::TempDir dir("speech_wav");
  std::string e;
  auto wav = OpenWavFolder((dir.path() / "wav").string(), -1.5, &e);
  ASSERT_TRUE(wav) << e;
  std::vector<std::unique_ptr<AudioOut>> outs;
  outs.push_back(std::move(wav));
  SpeechChannel channel({}, Voice(), std::move(outs));
  channel.Offer(Door(1, 0, 2.0), 0);
  for (double t = 0; t < 4; t += 0.01) channel.Tick(t);
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(dir.path() / "wav")) files.push_back(f.path());
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].filename().string(), "0001-1.50s.wav");  // its time since the origin
  const std::string bytes = test::ReadFile(files[0]);
  ASSERT_GT(bytes.size(), 44u);
  EXPECT_EQ(bytes.substr(0, 4), "RIFF");
  EXPECT_EQ(bytes.substr(8, 8), "WAVEfmt ");
  // The data chunk holds every sample: a second of speech or more at 22050 Hz, 16-bit.
  EXPECT_GT(bytes.size() - 44, size_t(22050 * 2));
  EXPECT_EQ(channel.error(), "");
}

TEST(SpeechOutputs, AlsasNullDeviceTakesTheSamplesAndAMissingOneSaysSo) {
  std::string e;
  auto null = OpenSoundOutput("null", &e);
  ASSERT_TRUE(null) << e;
  null->Begin(1, "x", 0, 22050);
  const std::vector<int16_t> samples(2205, 1000);
  null->Write(samples);
  null->End(true);
  EXPECT_EQ(null->error(), "");
  EXPECT_FALSE(OpenSoundOutput("lintel_no_such_pcm", &e));
  EXPECT_NE(e.find("no sound output 'lintel_no_such_pcm'"), std::string::npos) << e;
}

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

TEST(SpeechThread, SpeaksOnItsOwnThreadAndReportsTheLatency) {
  auto out = std::make_unique<MemoryOut>();
  const MemoryOut* memory = out.get();
  std::vector<std::unique_ptr<AudioOut>> outs;
  outs.push_back(std::move(out));
  ChannelOptions o;
  o.voice.rate_wpm = 450;  // short phrases: the test drains sooner
  SpeechThread thread(std::make_unique<SpeechChannel>(o, Voice(), std::move(outs), Now), Now);
  Utterance u = Door(1, Now(), 2.0);
  thread.Offer(u, u.decided_s);
  ASSERT_TRUE(thread.Drain(30));
  const auto reports = thread.TakeReports();
  ASSERT_GE(reports.size(), 2u);
  EXPECT_EQ(reports[0].kind, SpeechReport::Kind::kBegun);
  EXPECT_GE(reports[0].latency_ms, 0);
  EXPECT_EQ(reports.back().kind, SpeechReport::Kind::kFinished);
  ASSERT_EQ(memory->clips().size(), 1u);  // read after Drain: the thread is idle
  EXPECT_EQ(memory->clips()[0].text, "doorway on the left, two metres");
}

TEST(SpeechThread, AnExceptionInTheThreadIsReportedAndNothingElseStops) {
  SpeechThread thread(std::make_unique<SpeechChannel>(
                          ChannelOptions{}, Voice(), std::vector<std::unique_ptr<AudioOut>>{}, Now),
                      Now);
  ArmFault("speech");
  thread.Offer(Door(1, Now(), 2.0), Now());
  EXPECT_TRUE(thread.Drain(30));
  EXPECT_NE(thread.error().find("speech"), std::string::npos) << thread.error();
  thread.Offer(Door(2, Now(), 2.0), Now());  // not taken: the thread has ended
  EXPECT_TRUE(thread.Drain(0));              // so nothing waits, and the end is not delayed
}

}  // namespace
}  // namespace lintel::speech
