"""Campaigns: many headless runs of the same cores (seeds × seas × parameter grids × model error)
on Dask distributed, their results in one Parquet file, and the report that sums them up."""
