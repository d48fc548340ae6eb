"""The command line the long_box scripts share: [--out NAME] LABEL=RUN [LABEL=RUN ...].
parse(argv, default_name, usage) returns (NAME, [(LABEL, RUN), ...]) or exits with usage."""
import sys


def parse(argv, default_name, usage):
    args = argv[1:]
    name = default_name
    if len(args) >= 2 and args[0] == "--out":
        name, args = args[1], args[2:]
    if not args or any("=" not in a for a in args):
        sys.exit(usage)
    return name, [tuple(a.rsplit("=", 1)) for a in args]
