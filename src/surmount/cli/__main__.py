import sys

from surmount.cli.main import main

sys.exit(main())
