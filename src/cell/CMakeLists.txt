# Sources of the cell layer.
