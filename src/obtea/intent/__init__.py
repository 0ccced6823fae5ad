"""Intent understanding: from a natural-language instruction to a goal formula over a domain."""
