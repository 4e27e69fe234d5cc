"""Prints where the package goes under an install prefix, relative to it: a virtual
environment's site-packages, else the prefix's directory that this interpreter searches
(Debian: lib/pythonX.Y/dist-packages for /usr/local), else lib/pythonX.Y/site-packages."""

import os
import sys
import sysconfig

prefix = os.path.abspath(sys.argv[1])
xy = f"python{sys.version_info[0]}.{sys.version_info[1]}"
standard = sysconfig.get_path("platlib", "posix_prefix", {"base": prefix, "platbase": prefix})
chosen = standard
if not os.path.exists(os.path.join(prefix, "pyvenv.cfg")):
    searched = {os.path.abspath(p) for p in sys.path}
    for c in (os.path.join(prefix, "lib", xy, "dist-packages"),
              os.path.join(prefix, "lib", "python3", "dist-packages"), standard):
        if os.path.abspath(c) in searched:
            chosen = c
            break
print(os.path.relpath(chosen, prefix), end="")
