"""Synthesis solver, evaluation and the queue's job functions."""
