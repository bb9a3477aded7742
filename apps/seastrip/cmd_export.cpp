// seastrip export CASE --format wamit -o BASE: a case's zero-speed results in
// another program's files (issue 7). WAMIT for now; the writers live in lib/seastrip/io.
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "seastrip/io/hull_files.hpp"
#include "seastrip/io/json.hpp"
#include "seastrip/io/wamit.hpp"
#include "seastrip/section/section_model.hpp"

namespace seastrip::cli {

void add_export_command(CLI::App& app) {
  enum class ExportFormat { wamit };
  struct Options {
    std::string case_path;
    ExportFormat format = ExportFormat::wamit;
    std::string path;
    double wamit_length = 1.0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("export", "Write a case's results in another program's file formats");
  cmd->add_option("case", opt->case_path, "Case file (YAML)")->required();
  const std::map<std::string, ExportFormat> formats{{"wamit", ExportFormat::wamit}};
  cmd->add_option("--format", opt->format, "Output format")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case))
      ->default_str("wamit");
  cmd->add_option("-o,--output", opt->path, "Base name of the files (wamit: PATH.1, PATH.3, PATH.4, PATH.hst)")
      ->required();
  cmd->add_option("--wamit-length", opt->wamit_length, "WAMIT's length scale ULEN [m] for the nondimensional values")
      ->default_val(1.0);
  cmd->callback([opt] {
    const io::PreparedCase pc = io::prepare_case(io::read_case_file(opt->case_path));
    const SeakeepingInput input = io::seakeeping_input(pc);
    // Checked before the run, so a case without speed 0 fails at once.
    io::check_wamit_export(input, opt->wamit_length);
    const auto model = make_section_model(pc.case_file.analysis.method);
    const SeakeepingResult result = run_seakeeping(input, *model);
    warn(pc.warnings);
    warn(result.warnings);
    for (const auto& p : io::write_wamit(opt->path, input, result, opt->wamit_length))
      std::cout << "wrote " << p.string() << '\n';
    std::cout << fmt::format(
        "zero speed, about G, ULEN = {} m. PER -1 and PER 0 rows of the .1 file carry A at the lowest and highest "
        "computed frequency (strip theory gives no true zero- or infinite-frequency limits here)\n",
        opt->wamit_length);
  });
}

}  // namespace seastrip::cli
