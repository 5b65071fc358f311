# CLI tests: run the real binary and check exit codes and messages.
function(orogen_cli_test name rc regex)
  add_test(NAME cli.${name} COMMAND ${OROGEN_EXPECT} ${rc} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

set(O $<TARGET_FILE:orogen>)
orogen_cli_test(help_lists_generate 0 "^  generate " -- ${O} --help)
orogen_cli_test(help_lists_render 0 "^  render " -- ${O} --help)
orogen_cli_test(version 0 "^orogen [0-9]+\\.[0-9]+\\.[0-9]+" --lines 1 -- ${O} --version)
orogen_cli_test(unknown_flag 2 "^error: .*--bogus" --lines 1 -- ${O} --bogus)
orogen_cli_test(unknown_subcommand 2 "^error: " --lines 1 -- ${O} frobnicate now)
orogen_cli_test(generate_negative_size 2 "^error: --size -3: must be between 2 and 16385$" --lines 1
                -- ${O} generate --size -3)
orogen_cli_test(generate_zero_size 2 "^error: --size 0: must be between 2 and 16385$" --lines 1
                -- ${O} generate --size 0)
orogen_cli_test(generate_bad_size_text 2 "^error: --size big: expected N, WxH" --lines 1
                -- ${O} generate --size big)
