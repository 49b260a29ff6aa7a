# Placeholder actor config for tests/deploy/launch_test.cpp (the fake actor ignores it).
{}
