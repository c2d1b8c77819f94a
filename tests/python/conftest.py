"""The workflow's Python package, repose_workflow, is imported from workflow/scripts, as the rules
import it."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "workflow", "scripts"))
