format: pipetool/scene-1
name: room_0082
cell: 0.1
room: [6.9, 8.9, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.6]
- kind: column
  min: [0.0, 8.3, 0.0]
  max: [0.6, 8.9, 3.6]
- kind: column
  min: [0.0, 3.6, 0.0]
  max: [0.6, 4.2, 3.6]
- kind: column
  min: [6.3, 0.0, 0.0]
  max: [6.9, 0.6, 3.6]
- kind: column
  min: [6.3, 8.3, 0.0]
  max: [6.9, 8.9, 3.6]
- kind: column
  min: [6.3, 3.6, 0.0]
  max: [6.9, 4.2, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [6.9, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 8.5, 2.9]
  max: [6.9, 8.9, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.4, 8.9, 3.6]
  role: main
- kind: beam
  min: [6.5, 0.0, 2.9]
  max: [6.9, 8.9, 3.6]
  role: main
- kind: beam
  min: [0.0, 3.7, 2.9]
  max: [6.9, 4.1, 3.6]
  role: main
- kind: beam
  min: [2.8, 0.0, 3.1]
  max: [3.0, 8.9, 3.6]
  role: secondary
- kind: beam
  min: [5.4, 0.0, 3.1]
  max: [5.6, 8.9, 3.6]
  role: secondary
pipes:
- id: p1
  start: [0.0, 6.85, 1.45]
  end: [4.45, 0.0, 0.65]
  diameter: 0.1
