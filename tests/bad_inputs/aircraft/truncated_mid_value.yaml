name: Ryan Navion
description: >
  Nelson, Flight Stability and Automatic Control, 2nd ed., Appendix B. Thrust
  range and control limits are assumptions (see comments).
mass:
  weight_lb: 
