name: Ryan Navion
description: >
  Nelson, Flight Stability and Automatic Control, 2nd ed., Appendix B. Thrust
  range and control limits are assumptions (see comments).
mass:
  weight_lb: 2750
  Ixx_slug_ft2: 1048
  Iyy_slug_ft2: 3000
  Izz_sl