"""``python -m ppps.book``: run the notebooks that changed, then build the book."""
import sys

from .driver import main

sys.exit(main())
