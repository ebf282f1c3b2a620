// momask: the MoMask Studio engine, headless.
#include <cstdio>
#include <exception>

#include "app/cli/Command.h"
#include "engine/util/Error.h"

int main(int argc, char** argv) {
    CLI::App app{"momask: text to 3D character animation (MoMask++), headless"};
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Print help for every command");
    momask::cli::addBvhCommands(app);
    momask::cli::addDatasetCommands(app);
    momask::cli::addTrainCommands(app);
    momask::cli::addFineTuneCommand(app);
    momask::cli::addGenerateCommands(app);
    momask::cli::addBenchCommands(app);
    momask::cli::addEvalCommands(app);
    momask::cli::addCharacterCommands(app);
    momask::cli::addExportCommands(app);
    momask::cli::addTimelineCommands(app);
    momask::cli::addRewriteCommands(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const momask::Error& e) {
        std::fprintf(stderr, "momask: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "momask: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
