format: pipetool/scene-1
name: room_0083
cell: 0.1
room: [6.9, 6.4, 3.1]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.1]
- kind: column
  min: [0.0, 5.7, 0.0]
  max: [0.7, 6.4, 3.1]
- kind: column
  min: [6.2, 0.0, 0.0]
  max: [6.9, 0.7, 3.1]
- kind: column
  min: [6.2, 5.7, 0.0]
  max: [6.9, 6.4, 3.1]
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [6.9, 0.3, 3.1]
  role: main
- kind: beam
  min: [0.0, 6.1, 2.4]
  max: [6.9, 6.4, 3.1]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.4]
  max: [0.3, 6.4, 3.1]
  role: main
- kind: beam
  min: [6.6, 0.0, 2.4]
  max: [6.9, 6.4, 3.1]
  role: main
- kind: beam
  min: [2.2, 0.0, 2.8]
  max: [2.4, 6.4, 3.1]
  role: secondary
- kind: beam
  min: [5.5, 0.0, 2.8]
  max: [5.7, 6.4, 3.1]
  role: secondary
pipes:
- id: p1
  start: [0.0, 4.05, 0.75]
  end: [6.9, 2.15, 0.35]
  diameter: 0.1
