include: {file: x.yaml}
