# Google Benchmark programs are added by each layer's bench file.
