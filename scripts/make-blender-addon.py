#!/usr/bin/env python3
# Packs plugins/blender/tessera_blender into a zip that Blender installs (Preferences > Add-ons >
# Install...): the package directory at the top of the archive, Python sources only.
#
#   python3 scripts/make-blender-addon.py [OUTPUT.zip]   (default build/tessera_blender.zip)

import os
import sys
import zipfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
PACKAGE = os.path.join(ROOT, "plugins", "blender", "tessera_blender")


def main():
    output = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build",
                                                                "tessera_blender.zip")
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    with zipfile.ZipFile(output, "w", zipfile.ZIP_DEFLATED) as archive:
        for name in sorted(os.listdir(PACKAGE)):
            if name.endswith(".py"):
                archive.write(os.path.join(PACKAGE, name), "tessera_blender/" + name)
    print("wrote", output)


main()
