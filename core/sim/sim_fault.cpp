#include "core/sim/sim_fault.h"

#include <cmath>
#include <cstdlib>

namespace lintel::sim {
namespace {

constexpr std::pair<SimFaultKind, const char*> kNames[] = {
    {SimFaultKind::kUnplug, "unplug"},
    {SimFaultKind::kStall, "stall"},
    {SimFaultKind::kNoise, "noise"},
    {SimFaultKind::kLaserDead, "laser-dead"},
    {SimFaultKind::kLaserForge, "laser-forge"}};

// Whole strings, finite, not negative: "1x", "nan", "-2" are refused, not half-read.
bool Seconds(const std::string& text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(*out) && *out >= 0;
}

}  // namespace

std::optional<SimFaultKind> SimFaultFromString(const std::string& name) {
  for (const auto& [kind, n] : kNames)
    if (name == n) return kind;
  return std::nullopt;
}

const char* ToString(SimFaultKind kind) {
  for (const auto& [k, n] : kNames)
    if (k == kind) return n;
  return "?";
}

std::optional<SimFault> ParseSimFault(const std::string& text, std::string* error) {
  const auto at = text.find('@');
  if (at == std::string::npos) {
    *error = "--sim-fault " + text + ": expected KIND@START[+DURATION]";
    return std::nullopt;
  }
  const auto kind = SimFaultFromString(text.substr(0, at));
  if (!kind) {
    *error = "--sim-fault " + text + ": KIND is unplug, stall, noise, laser-dead or laser-forge";
    return std::nullopt;
  }
  SimFault f;
  f.kind = *kind;
  const std::string rest = text.substr(at + 1);
  const auto plus = rest.find('+');
  if (!Seconds(rest.substr(0, plus), &f.start_s) ||
      (plus != std::string::npos && !Seconds(rest.substr(plus + 1), &f.duration_s))) {
    *error = "--sim-fault " + text + ": START and DURATION are seconds, finite and not negative";
    return std::nullopt;
  }
  return f;
}

}  // namespace lintel::sim
