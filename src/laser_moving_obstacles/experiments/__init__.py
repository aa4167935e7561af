"""Reproduction of Dekan et al. (2018): Table 2 on its scene, the four experiments of
"Verification and experiments" with wheel odometry and with laser odometry, the real
figure-eight recording, and the short evaluation printed by the demo."""
