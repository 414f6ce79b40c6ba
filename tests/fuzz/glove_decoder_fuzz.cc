// libFuzzer target: the glove's decoder on arbitrary bytes. A pattern it plays must respect
// the protocol's limits, and encoding it again must give the same pattern.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/protocol/glove_protocol.h"

using namespace lintel::protocol;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  GloveDecoder glove;
  std::vector<GloveDecoder::Event> events;
  glove.Feed({data, size}, &events);
  for (const auto& e : events) {
    (void)DescribeGlove(e.ack);
    if (e.kind != GloveDecoder::Event::Kind::kPlay) continue;
    if (PatternProblem(e.pattern)) std::abort();  // the glove accepted an invalid pattern
    GloveDecoder again;
    std::vector<GloveDecoder::Event> back;
    again.Feed(PatternBytes(e.pattern), &back);
    if (back.size() != 1 || !(back[0].pattern == e.pattern)) std::abort();
  }
  return 0;
}
