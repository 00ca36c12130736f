# Guenter et al. 2012 ("Foveated 3D Graphics") comparison setup (docs/foveation.md): a 1920x1080 panel 51 cm
# wide viewed from 59 cm. The paper gives no height: it follows from square pixels, 510·1080/1920 = 286.875 mm.
kind: desktop
description: Guenter 2012 desktop, 1920x1080 panel 510 mm wide at 590 mm
resolution: [1920, 1080]
width_mm: 510
viewer_distance_mm: 590
ipd_mm: 64
