format: pipetool/scene-1
name: room_0097
cell: 0.1
room: [5.2, 5.1, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.4, 0.4, 3.6]
- kind: column
  min: [0.0, 4.7, 0.0]
  max: [0.4, 5.1, 3.6]
- kind: column
  min: [4.8, 0.0, 0.0]
  max: [5.2, 0.4, 3.6]
- kind: column
  min: [4.8, 4.7, 0.0]
  max: [5.2, 5.1, 3.6]
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [5.2, 0.3, 3.6]
  role: main
- kind: beam
  min: [0.0, 4.8, 3.0]
  max: [5.2, 5.1, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.0]
  max: [0.3, 5.1, 3.6]
  role: main
- kind: beam
  min: [4.9, 0.0, 3.0]
  max: [5.2, 5.1, 3.6]
  role: main
- kind: beam
  min: [2.0, 0.0, 3.2]
  max: [2.2, 5.1, 3.6]
  role: secondary
pipes:
- id: p1
  start: [4.35, 5.1, 2.65]
  end: [0.75, 0.0, 0.35]
  diameter: 0.1
