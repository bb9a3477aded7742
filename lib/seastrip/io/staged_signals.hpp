#pragma once
// The temporaries of staged_files.hpp and the termination signals.

namespace seastrip::io {

// Removes, from SIGINT's and SIGTERM's handler, every temporary staged (and
// every probe of check_output_path) not yet committed or discarded, then lets
// the signal end the process as it would have (its default action): an
// interrupted run leaves neither a partial target nor a hidden temporary.
// Installed once, by the CLI's main; the handler only calls unlink() on the
// registered paths (async-signal-safe).
void remove_temporaries_on_termination_signals();

}  // namespace seastrip::io
