#!/usr/bin/env python3
"""Exits 1 unless every argument is a valid image: a PNG with its signature that matplotlib
decodes to a non-empty bitmap, or an SVG that parses as XML with an <svg> root."""
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402

ok = True
for path in sys.argv[1:]:
    try:
        if path.endswith(".png"):
            with open(path, "rb") as f:
                if f.read(8) != b"\x89PNG\r\n\x1a\n":
                    raise ValueError("no PNG signature")
            pixels = matplotlib.image.imread(path)
            if pixels.ndim < 2 or pixels.shape[0] < 50 or pixels.shape[1] < 50:
                raise ValueError(f"implausible size {pixels.shape}")
            if pixels.std() == 0:
                raise ValueError("blank image")
        elif path.endswith(".svg"):
            root = ET.parse(path).getroot()
            if not root.tag.endswith("svg"):
                raise ValueError(f"root element is {root.tag}")
        else:
            raise ValueError("neither .png nor .svg")
        print(f"ok: {path}")
    except Exception as e:  # noqa: BLE001 - every failure is reported the same way
        print(f"invalid image {path}: {e}", file=sys.stderr)
        ok = False
sys.exit(0 if ok else 1)
