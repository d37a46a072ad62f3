# One small program per course topic.
