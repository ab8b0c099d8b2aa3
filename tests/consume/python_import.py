"""Imports the agrimot package installed by consume.install and checks that it is that one."""

import os
import sys

import agrimot

prefix = os.path.realpath(sys.argv[1])
where = os.path.realpath(agrimot.__file__)
if not where.startswith(prefix + os.sep):
    sys.exit(f"agrimot was imported from {where}, not from the installed prefix {prefix}")
error = agrimot.InvalidArgument("x")
if not isinstance(error, ValueError):
    sys.exit("agrimot.InvalidArgument is not a ValueError")
print(f"agrimot {agrimot.__version__} from {where}")
