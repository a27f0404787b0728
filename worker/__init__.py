"""The queue: job records (SQLite or Redis), huey, the job functions, the runner and the reaper."""
