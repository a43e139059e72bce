"""`python -m exactgrasp` runs the command line (see exactgrasp.cli)."""
import sys

from exactgrasp.cli import main

sys.exit(main())
