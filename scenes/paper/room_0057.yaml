format: pipetool/scene-1
name: room_0057
cell: 0.1
room: [5.1, 8.9, 2.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 2.9]
- kind: column
  min: [0.0, 8.4, 0.0]
  max: [0.5, 8.9, 2.9]
- kind: column
  min: [0.0, 4.5, 0.0]
  max: [0.5, 5.0, 2.9]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.1, 0.5, 2.9]
- kind: column
  min: [4.6, 8.4, 0.0]
  max: [5.1, 8.9, 2.9]
- kind: column
  min: [4.6, 4.5, 0.0]
  max: [5.1, 5.0, 2.9]
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [5.1, 0.3, 2.9]
  role: main
- kind: beam
  min: [0.0, 8.6, 2.2]
  max: [5.1, 8.9, 2.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.2]
  max: [0.3, 8.9, 2.9]
  role: main
- kind: beam
  min: [4.8, 0.0, 2.2]
  max: [5.1, 8.9, 2.9]
  role: main
- kind: beam
  min: [0.0, 4.6, 2.2]
  max: [5.1, 4.9, 2.9]
  role: main
- kind: beam
  min: [3.2, 0.0, 2.4]
  max: [3.4, 8.9, 2.9]
  role: secondary
pipes:
- id: p1
  start: [1.75, 0.0, 1.65]
  end: [3.35, 8.9, 1.65]
  diameter: 0.1
