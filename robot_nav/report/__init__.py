"""What sweep reports and comparisons share: Markdown tables, the colours and map
picture of every figure, and the map file a sweep saves for its figures."""
