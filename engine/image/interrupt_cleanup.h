#pragma once
// What a host does on SIGINT (Ctrl-C) or SIGTERM while it may be writing
// outputs: delete the temporaries of writeFileAtomically, say on stderr that
// the run was interrupted and that no partial output is left, and die of the
// same signal, so the parent sees it (a shell reports exit status 130 for
// SIGINT, 143 for SIGTERM).
namespace spec::image {

// Installs the handlers for SIGINT and SIGTERM. `program` (kept, not copied)
// starts the message: "<program>: interrupted by SIGTERM (no partial output is left)".
void installInterruptCleanup(const char* program);

}  // namespace spec::image
