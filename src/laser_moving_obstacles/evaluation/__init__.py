"""Evaluation of a detector run against ground truth: the paper's simplification RMSE (eqs. 17-18),
odometry error, detection statistics, plots and reports. The metric functions take numpy arrays
and plain records, so rospy analysis scripts can call them directly."""
