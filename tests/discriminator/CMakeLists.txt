# tests for discriminator
