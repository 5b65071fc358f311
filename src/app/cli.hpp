// The orogen command line: `orogen [PROJECT] | generate | render | analyze`, parsed with CLI11.
//
// Exit codes: 0 ok, 1 runtime error, 2 bad usage. A user error is one line on stderr:
// "error: WHAT: what is allowed".
#pragma once

namespace orogen::app {

int runCli(int argc, char** argv);

}  // namespace orogen::app
