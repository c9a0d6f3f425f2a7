# Sources of the volume layer.
