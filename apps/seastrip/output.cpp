#include <cstdio>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "seastrip/io/atomic_file.hpp"
#include "seastrip/io/json.hpp"
#include "seastrip/section/section_model.hpp"

namespace seastrip::cli {

void add_output_options(CLI::App& command, OutputOptions& options, bool offer_csv) {
  std::map<std::string, Format> formats{{"text", Format::text}, {"json", Format::json}};
  if (offer_csv) formats.emplace("csv", Format::csv);
  command.add_option("--format", options.format, "Output format")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case))
      ->default_str("text");
  command.add_option("-o,--output", options.path, "Write to FILE instead of stdout (atomically)");
}

void emit(const OutputOptions& options, const std::string& content) {
  if (options.path.empty()) {
    std::fwrite(content.data(), 1, content.size(), stdout);
    std::fflush(stdout);
  } else {
    io::write_file_atomically(options.path, content);
  }
}

std::string to_text(const nlohmann::json& json) { return json.dump(2) + "\n"; }

void warn(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "warning: " << w << '\n';
}

CaseRun run_case(const std::string& case_path) {
  CaseRun run;
  run.pc = io::prepare_case(io::read_case_file(case_path));
  run.input = io::seakeeping_input(run.pc);
  const auto model = make_section_model(run.pc.case_file.analysis.method);
  run.result = run_seakeeping(run.input, *model);
  return run;
}

}  // namespace seastrip::cli
