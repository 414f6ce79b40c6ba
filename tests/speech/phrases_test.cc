#include "core/speech/phrases.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/temp_dir.h"

namespace lintel::speech {
namespace {

const PhraseTable& En() { return BuiltInPhrases(SpeechLanguage::kEnglish); }

TEST(Phrases, ADoorwaySaysItsSideDistanceAndWidthClass) {
  EXPECT_EQ(DoorwayPhrase(En(), {2.4, 30, 0.9}), "doorway on the left, two and a half metres");
  EXPECT_EQ(DoorwayPhrase(En(), {1.9, -40, 0.7}), "doorway on the right, two metres, narrow");
  EXPECT_EQ(DoorwayPhrase(En(), {4.4, 2, 1.5}), "doorway ahead, four metres, wide");
  // The side follows the announcement's own text: 5 degrees either way is ahead.
  EXPECT_EQ(DoorwayPhrase(En(), {3, 5.5, 0.9}), "doorway on the left, three metres");
}

TEST(Phrases, DistancesAreRoundedToWhatAPersonUses) {
  EXPECT_EQ(DistanceWords(En(), 0.5), "less than one metre");
  EXPECT_EQ(DistanceWords(En(), 0.9), "one metre");
  EXPECT_EQ(DistanceWords(En(), 1.3), "one and a half metres");
  EXPECT_EQ(DistanceWords(En(), 2.2), "two metres");
  EXPECT_EQ(DistanceWords(En(), 2.8), "three metres");
  EXPECT_EQ(DistanceWords(En(), 3.6), "four metres");  // whole metres beyond 3 m
  EXPECT_EQ(DistanceWords(En(), 12.2), "twelve metres");
}

TEST(Phrases, GermanIsBuiltIn) {
  const PhraseTable& de = BuiltInPhrases(SpeechLanguage::kGerman);
  EXPECT_EQ(de.voice, "de");
  EXPECT_EQ(DoorwayPhrase(de, {2.4, 30, 0.9}), "Tür links, zweieinhalb Meter");
  EXPECT_EQ(SafetyPhrase(de, SafetyMessage::kEmergencyStop), "Nothalt");
}

TEST(Phrases, EverySafetyMessageHasWords) {
  for (SafetyMessage m :
       {SafetyMessage::kLaserFault, SafetyMessage::kCameraStalled, SafetyMessage::kControllerLost,
        SafetyMessage::kEmergencyStop, SafetyMessage::kNoLongerConfirmed})
    for (SpeechLanguage l : {SpeechLanguage::kEnglish, SpeechLanguage::kGerman})
      EXPECT_FALSE(SafetyPhrase(BuiltInPhrases(l), m).empty()) << SafetyMessageKey(m);
}

class PhraseFile : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) {
    const std::string path = dir_ / "phrases.json";
    std::ofstream(path) << text;
    return path;
  }
  test::TempDir dir_{"phrases"};
};

TEST_F(PhraseFile, ATranslationReplacesTheKeysItGives) {
  std::string e;
  const auto t = LoadPhraseTable(
      Write(R"({"language": "en", "voice": "en-us", "kind": "door", "side.left": "to your left"})"),
      &e);
  ASSERT_TRUE(t) << e;
  EXPECT_EQ(t->voice, "en-us");
  EXPECT_EQ(DoorwayPhrase(*t, {2, 20, 0.9}), "door to your left, two metres");
}

TEST_F(PhraseFile, AnUnknownKeyOrALostPlaceholderIsRefusedByName) {
  std::string e;
  EXPECT_FALSE(LoadPhraseTable(Write(R"({"sied.left": "links"})"), &e));
  EXPECT_NE(e.find("unknown key 'sied.left'"), std::string::npos) << e;
  EXPECT_FALSE(LoadPhraseTable(Write(R"({"doorway": "{kind} {side}"})"), &e));
  EXPECT_NE(e.find("doorway: the template lost its {distance}"), std::string::npos) << e;
  EXPECT_FALSE(LoadPhraseTable(Write(R"({"kind": 3})"), &e));
  EXPECT_NE(e.find("kind: expected a string"), std::string::npos) << e;
  EXPECT_FALSE(LoadPhraseTable(Write("{not json"), &e));
  EXPECT_NE(e.find("phrases.json"), std::string::npos) << e;
}

}  // namespace
}  // namespace lintel::speech
