# Sources of the fiber layer.
