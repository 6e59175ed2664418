# plugin: targets are added here as the room grows.
