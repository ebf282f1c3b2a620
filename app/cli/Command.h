#pragma once
// How the `momask` command line is put together: each command group registers its subcommands on
// the CLI11 app. A subcommand's callback throws momask::Error on user errors; main prints the one
// line and exits non-zero.
#include <CLI/CLI.hpp>

namespace momask::cli {

void addBvhCommands(CLI::App& app);
void addDatasetCommands(CLI::App& app);
void addTrainCommands(CLI::App& app);
void addFineTuneCommand(CLI::App& app);   // `finetune`, in TrainCommands.cpp
void addGenerateCommands(CLI::App& app);
void addBenchCommands(CLI::App& app);
void addEvalCommands(CLI::App& app);
void addEvalBenchmarkCommand(CLI::App& evalGroup);   // `eval benchmark`, called by addEvalCommands
void addEvalTextUsageCommand(CLI::App& evalGroup);   // `eval text-usage`, called by addEvalCommands
void addEvalScalesCommand(CLI::App& evalGroup);      // `eval scales`, called by addEvalCommands
void addCharacterCommands(CLI::App& app);
void addExportCommands(CLI::App& app);
void addTimelineCommands(CLI::App& app);
void addRewriteCommands(CLI::App& app);

}  // namespace momask::cli
