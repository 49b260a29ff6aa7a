# Placeholder learner config for tests/deploy/launch_test.cpp (the fake learner ignores it).
{}
