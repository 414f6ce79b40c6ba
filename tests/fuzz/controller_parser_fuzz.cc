// libFuzzer target: the controller's stream parser on arbitrary bytes in arbitrary chunks.
// Besides crashes and sanitizer reports, it checks that every packet it accepts encodes back
// to bytes that parse to the same packet, and that its counters add up.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/protocol/controller_protocol.h"

using lintel::protocol::StreamParser;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  StreamParser parser;
  std::vector<StreamParser::Event> events;
  // The first byte picks the chunk size, so chunk boundaries are fuzzed too.
  const size_t chunk = 1 + data[0] % 7;
  for (size_t i = 1; i < size; i += chunk)
    parser.Feed({data + i, std::min(chunk, size - i)}, &events);
  size_t packets = 0;
  for (const auto& e : events) {
    if (e.kind != StreamParser::Event::Kind::kPacket) continue;
    ++packets;
    StreamParser again;
    std::vector<StreamParser::Event> back;
    const auto bytes = lintel::protocol::Encode(e.packet);
    again.Feed(bytes, &back);
    if (back.size() != 1 || back[0].kind != StreamParser::Event::Kind::kPacket ||
        !(back[0].packet == e.packet))
      std::abort();
    (void)lintel::protocol::Describe(e.packet);
  }
  if (packets != parser.packets()) std::abort();
  return 0;
}
