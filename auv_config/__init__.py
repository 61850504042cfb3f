"""Configuration: scenarios, vehicles, seas and the registries of navigators, guidance laws and
controllers, validated from the YAML under config/ before anything starts (one error naming the
field and the allowed range)."""
