/* main.c — prt's entry point: parse the command line and dispatch to render, compare or a dump. */
#include <limits.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli/options.h"
#include "cli/repl.h"
#include "cli/signature.h"

int main(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "-i") || !strcmp(argv[1], "repl")))
        return repl_main(argc - 1, argv + 1);   /* the REPL (cli/repl.c) */
    if (cli_signature_requested(argc, argv))    /* --signature (cli/signature.c) */
        return cli_signature_requested(argc, argv) == 2 ? cli_signature_compare_main(argc, argv)
                                                        : cli_signature_main(argc, argv);
    CliOptions o;
    cli_options_init(&o);
    int rc = cli_parse_args(&o, argc, argv);
    if (rc == 0) {
        switch (o.mode) {
        case CLI_HELP:
            cli_print_help(stdout);
            break;
        case CLI_VERSION:
            cli_print_version(stdout);
            break;
        case CLI_COMPARE: {
            char self[PATH_MAX];
            ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
            if (n > 0)
                self[n] = '\0';
            else
                snprintf(self, sizeof self, "%s", argv[0]);
            rc = cli_run_compare(&o, self);
            break;
        }
        case CLI_DUMP_TOKENS:
        case CLI_DUMP_AST:
        case CLI_DUMP_GRAPH:
            rc = cli_run_dump(&o);
            break;
        case CLI_RENDER:
            rc = cli_run_render(&o);
            break;
        case CLI_TRACE_PIXEL:
            rc = cli_run_trace_pixel(&o);
            break;
        }
    }
    cli_options_free(&o);
    if (fflush(stdout) != 0 && rc == 0)
        rc = 1;
    return rc;
}
