"""Exact solutions and metrics for the validation cases."""
