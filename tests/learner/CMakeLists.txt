# tests for learner
