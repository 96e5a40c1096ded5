# generated types
