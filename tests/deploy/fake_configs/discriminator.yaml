# Placeholder discriminator config for tests/deploy/launch_test.cpp (the fake discriminator ignores it).
{}
