// The one table of tunable parameters. Sliders, the JSON config, `--set key=value`,
// `--dump-config` and docs/parameters.md are all generated from it.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/params/params.h"

namespace lintel {

enum class ParamType { kInt, kDouble, kBool, kEnum };

struct ParamSpec {
  std::string_view key;  // "group.name", e.g. "vertical.hough_min_votes"
  ParamType type;
  double default_value;  // the `default` preset
  double thesis_value;   // the `thesis` preset (seed Appendix A)
  double min;
  double max;
  double step;  // slider step
  std::string_view unit;
  std::string_view help;                     // one line
  std::vector<std::string_view> enum_names;  // kEnum only: value i is enum_names[i]
  double (*get)(const DetectorParams&);
  void (*set)(DetectorParams&, double);

  std::string_view Group() const { return key.substr(0, key.find('.')); }
  // Text form of a value: "true", "chain", "40", "0.75".
  std::string Format(double value) const;
  // Parses the text form; nullopt with *error set when it is not a valid value.
  std::optional<double> Parse(std::string_view text, std::string* error) const;
};

std::span<const ParamSpec> ParamTable();
const ParamSpec* FindParam(std::string_view key);
// The closest key to `key` by edit distance, for "did you mean" messages ("" if none close).
std::string SuggestKey(std::string_view key);

// Built-in presets.
enum class Preset { kDefault, kThesis };
std::optional<Preset> PresetFromString(std::string_view name);
DetectorParams MakePreset(Preset preset);

// Checks every field against its range; returns one message per problem, empty when valid.
std::vector<std::string> Validate(const DetectorParams& params);

// Keys whose value differs from the `default` preset.
std::vector<std::string> ChangedKeys(const DetectorParams& params);
// Every parameter's value in table order: one set of parameters as a comparable key.
std::vector<double> ParamValues(const DetectorParams& params);

// Markdown reference of the whole table (docs/parameters.md is generated from this).
std::string ParamTableMarkdown();
// The whole docs/parameters.md page: a heading, how to set values, and the table.
std::string ParamDocs();

}  // namespace lintel
