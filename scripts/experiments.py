#!/usr/bin/python3
"""The experiment registry of a variety's results folder: every invocation of the workflow.

    /usr/bin/python3 scripts/experiments.py list --results results/<variety>
    /usr/bin/python3 scripts/experiments.py show ID --results results/<variety>
    /usr/bin/python3 scripts/experiments.py diff A B --results results/<variety>

An ID may be shortened to a prefix that names one experiment. An unknown id or a registry that
cannot be read exits 2 with a message naming it, and changes nothing (the database is opened
read-only). docs/workflow.md, "Experiments".
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "workflow",
                                "scripts"))
from repose_workflow.experiments import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
