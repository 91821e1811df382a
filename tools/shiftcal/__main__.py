"""``python -m shiftcal shiftmap|calibrate [options]`` (``--help`` on each)."""

from __future__ import annotations

import sys


def main() -> int:
    commands = ("shiftmap", "calibrate")
    if len(sys.argv) < 2 or sys.argv[1] not in commands:
        print(f"usage: python -m shiftcal {{{'|'.join(commands)}}} [options]   (--help on each)",
              file=sys.stderr)
        return 2
    command, rest = sys.argv[1], sys.argv[2:]
    if command == "shiftmap":
        from .shiftmap import main as run
    else:
        from .calibrate import main as run
    return run(rest)


if __name__ == "__main__":
    sys.exit(main())
