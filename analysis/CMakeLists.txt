# analysis: targets are added here as the room grows.
