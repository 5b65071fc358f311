#include "app/cli.hpp"

int main(int argc, char** argv) { return orogen::app::runCli(argc, argv); }
