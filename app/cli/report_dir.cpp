#include "app/cli/report_dir.h"

#include <cstdio>
#include <iostream>

#include "app/cli/cli_args.h"
#include "core/util/atomic_file.h"

namespace lintel {

int WriteReportDir(const std::filesystem::path& dir, const std::vector<ReportFile>& files,
                   const std::string& report, const std::string& wrote) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);  // a failure is the first file's to say
  std::string error;
  for (const ReportFile& f : files)
    if (!WriteFileAtomically((dir / f.name).string(), f.text, &error)) {
      std::cerr << "lintel: " << error << "\n";
      return kExitCannotOpen;
    }
  std::fputs(report.c_str(), stdout);
  std::printf("\n%s\n", wrote.c_str());
  return kExitOk;
}

}  // namespace lintel
