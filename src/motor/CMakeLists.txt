# Sources of the motor layer.
