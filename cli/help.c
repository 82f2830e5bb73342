/* help.c — the text of prt --help and prt --version. */
#include "cli/options.h"

#ifndef PACKAGE_VERSION
#define PACKAGE_VERSION "0.1.0"
#endif

static const char help_text[] =
    "Usage: prt [OPTION]... SCENE.pov [FILE.ini]...\n"
    "       prt compare SCENE.pov [OPTION]... [--diff HEAT.png] [--min-psnr DB] [--max-off F]\n"
    "                   [--keep DIR] [--povray PATH] [--signature]\n"
    "       prt -i [SCENE.pov] [OPTION]...   (also: prt repl) interactive session\n"
    "       prt --signature SIG.png [--signature-format=png|exr] SCENE.pov\n"
    "       prt --trace-pixel X,Y [--json] SCENE.pov   the ray tree of one pixel\n"
    "Render a POV-Ray 3.7 scene to an image (SCENE.png in the current directory by default).\n"
    "\n"
    "POV-Ray options (a '-' turns an on/off switch off; INI files and Key=Value settings\n"
    "such as Width=640 or Declare=Name=Value may stand among them):\n"
    "  +Ifile          scene file (or give it without +I)\n"
    "  +Ofile          output file; the format follows the extension (.png .tga .ppm .exr ...)\n"
    "  +Wn +Hn         image width and height in pixels (320 x 240)\n"
    "  +A[0.n] -A      anti-aliasing on (with threshold, 0.3) / off (default)\n"
    "  +AMn            anti-aliasing method 1 (adaptive) or 2 (recursive)\n"
    "  +Rn             anti-aliasing depth (3)\n"
    "  +J[n.n] -J      jitter on (with amount, 1.0) / off\n"
    "  +Lpath          add an include directory (repeatable)\n"
    "  +D -D           display on/off (accepted, no display)\n"
    "  +FN +FT +FP +FE output file type: PNG, TGA, PPM, OpenEXR (also +FC +FH +FJ +FB)\n"
    "  +UA -UA         alpha channel on/off\n"
    "  +WTn            render threads (default: one per core)\n"
    "  +V -V           verbose on/off\n"
    "  +Kn.n           clock value of a single image (Clock=; clock_on is then 1)\n"
    "  +KFIn +KFFn     animation: initial and final frame (Initial_Frame=, Final_Frame=);\n"
    "                  every frame is parsed and rendered, written as POV-Ray numbers them\n"
    "                  (SCENE1.png ... or SCENE01.png ..., as many digits as the final frame)\n"
    "  +KIn.n +KFn.n   initial and final clock of the animation (0 and 1; Initial_Clock=,\n"
    "                  Final_Clock=)\n"
    "  +SFn +EFn       render only the frames from +SF to +EF (frame numbers, or fractions\n"
    "                  below 1 of the animation; Subset_Start_Frame=, Subset_End_Frame=)\n"
    "  +KC -KC         cyclic animation on/off (Cyclic_Animation=); Frame_Step=n\n"
    "  +SRn +ERn +SCn +ECn   partial render: start/end row and column (pixels or 0.n)\n"
    "  +Qn, +GA..., +MB..., +X, +P   accepted and ignored\n"
    "\n"
    "GNU options:\n"
    "  -o, --output FILE       output file (as +O)\n"
    "  -W, --width N           image width (as +W)\n"
    "  -H, --height N          image height (as +H)\n"
    "  -I, --include-dir DIR   add an include directory (as +L)\n"
    "      --threads N         render threads (as +WT; 0: one per core)\n"
    "  -q, --quiet             no summary, progress or warnings (errors are still shown)\n"
    "      --stats             the summary also says what the tracer left out\n"
    "      --verbose           as +V\n"
    "      --dump-tokens       print the scene's tokens and stop\n"
    "      --dump-ast          print the scene's syntax tree and stop\n"
    "      --dump-graph        print the render graph and stop\n"
    "      --signature FILE    write the first object seen by each pixel, with a legend\n"
    "      --trace-pixel X,Y   print the ray tree of pixel X,Y (from the top left) and stop\n"
    "      --json              with --trace-pixel: print the tree as JSON\n"
    "      --texture-filter=mipmap|none   filter image textures over the pixel's footprint\n"
    "                          (none: the default, point sampling as POV-Ray)\n"
    "  -i, repl                read scene fragments interactively (.help lists the commands)\n"
    "  -h, --help              show this help\n"
    "      --version           show the version\n"
    "\n"
    "prt compare renders the scene with POV-Ray and with prt under the same options and\n"
    "prints psnr, rms, max, off, time and result lines; exit status 0 when it passes\n"
    "(psnr >= --min-psnr, 35, and off <= --max-off, 0.01), 1 when not, 2 when a renderer failed.\n"
    "  --diff HEAT.png   write a heat map of the difference\n"
    "  --keep DIR        keep both renders as DIR/povray.png and DIR/prt.png\n"
    "  --povray PATH     the POV-Ray program (povray)\n"
    "\n"
    "Include files are searched in the scene's directory, the +L/-I directories, $POVINC\n"
    "and /usr/share/povray-3.7/include.\n"
    "Exit status: 0 success, 1 scene error, 2 usage error.\n";

void cli_print_help(FILE *out)
{
    fputs(help_text, out);
}

void cli_print_version(FILE *out)
{
    fprintf(out, "prt " PACKAGE_VERSION " (POV-Ray 3.7 scene language)\n");
}
