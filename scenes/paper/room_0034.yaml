format: pipetool/scene-1
name: room_0034
cell: 0.1
room: [6.8, 6.5, 3.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.9]
- kind: column
  min: [0.0, 6.0, 0.0]
  max: [0.5, 6.5, 3.9]
- kind: column
  min: [6.3, 0.0, 0.0]
  max: [6.8, 0.5, 3.9]
- kind: column
  min: [6.3, 6.0, 0.0]
  max: [6.8, 6.5, 3.9]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [6.8, 0.3, 3.9]
  role: main
- kind: beam
  min: [0.0, 6.2, 3.2]
  max: [6.8, 6.5, 3.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.3, 6.5, 3.9]
  role: main
- kind: beam
  min: [6.5, 0.0, 3.2]
  max: [6.8, 6.5, 3.9]
  role: main
- kind: beam
  min: [0.0, 3.1, 3.4]
  max: [6.8, 3.3, 3.9]
  role: secondary
- kind: beam
  min: [0.0, 5.4, 3.4]
  max: [6.8, 5.6, 3.9]
  role: secondary
pipes:
- id: p1
  start: [0.65, 6.5, 2.55]
  end: [3.95, 0.0, 2.35]
  diameter: 0.1
