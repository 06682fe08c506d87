#!/usr/bin/env python3
"""Writes sphere_12_holes_3000.txt: 3000 points uniform on the unit sphere
without 12 caps of angular radius 10 degrees (holes about 2.8 spacings in
radius), seed 1, by the real-shapes benchmark's seeded_shapes.make()."""
import os, sys
import numpy as np
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '..', '..', '..', 'benchmark', 'real_shapes'))
import seeded_shapes

points, _ = seeded_shapes.make('holes:12:10', 3000, 1)
np.savetxt(os.path.join(here, 'sphere_12_holes_3000.txt'), points, fmt='%.6f')
