format: pipetool/scene-1
name: room_0006
cell: 0.1
room: [5.3, 7.0, 3.9]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.9]
- kind: column
  min: [0.0, 6.3, 0.0]
  max: [0.7, 7.0, 3.9]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.3, 0.7, 3.9]
- kind: column
  min: [4.6, 6.3, 0.0]
  max: [5.3, 7.0, 3.9]
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [5.3, 0.4, 3.9]
  role: main
- kind: beam
  min: [0.0, 6.6, 3.1]
  max: [5.3, 7.0, 3.9]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.1]
  max: [0.4, 7.0, 3.9]
  role: main
- kind: beam
  min: [4.9, 0.0, 3.1]
  max: [5.3, 7.0, 3.9]
  role: main
- kind: beam
  min: [2.5, 0.0, 3.3]
  max: [2.8, 7.0, 3.9]
  role: secondary
pipes:
- id: p1
  start: [5.3, 4.15, 1.65]
  end: [2.85, 7.0, 0.45]
  diameter: 0.1
