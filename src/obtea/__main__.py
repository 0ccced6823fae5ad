"""``python -m obtea``: the same command as the ``obtea`` console script."""

import sys

from .cli.main import main

sys.exit(main())
