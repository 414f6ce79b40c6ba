// What `tune` and `train` leave in their --report-dir, written one way for both: the folder
// made, every file through the atomic writer in the order given (an old report stays whole
// until its replacement is written), then the report printed and the files named.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lintel {

struct ReportFile {
  std::string name;  // within the folder: "report.md"
  std::string text;  // its bytes
};

// kExitOk, or kExitCannotOpen with the failure said on stderr (the files before it written).
// `report` goes to standard output, then `wrote` (the line that names what was written).
int WriteReportDir(const std::filesystem::path& dir, const std::vector<ReportFile>& files,
                   const std::string& report, const std::string& wrote);

}  // namespace lintel
